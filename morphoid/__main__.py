"""``python -m morphoid``: the command line."""

from morphoid.cli.app import main

main()
