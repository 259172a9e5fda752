"""Pictures of a robot's symmetries and modes."""
