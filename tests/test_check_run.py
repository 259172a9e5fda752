"""check.run: a Python caller pairs descriptions with specs and runs the gate as ``morphoid check`` does."""

import re
from pathlib import Path

import pytest
import yaml

from morphoid.check.run import expand_robots, plan_checks, run_checks, spec_name
from morphoid.cli.wording import cli_wording
from morphoid.errors import MissingSpec, MorphoidError, UsageError
from morphoid.io.morphosymm import morphosymm_config
from morphoid.symmetry.group import SymmetryGroup

SPECS = Path(__file__).resolve().parents[1] / "robot_specs"
SOLO12 = SPECS / "solo12.symmetry.yaml"
FLAG = re.compile(r"(?<![\w-])(--[a-z][\w-]*|-[a-zA-Z](?=\s|$))")  # as tests/test_cli_wording.py reads them


def test_a_folder_of_specs_pairs_by_name_and_collects_what_cannot_be_checked(tmp_path):
    (tmp_path / "solo12.symmetry.yaml").write_bytes(SOLO12.read_bytes())
    (tmp_path / "solo12.symmetry.npz").write_bytes(SOLO12.with_suffix(".npz").read_bytes())
    plan = plan_checks(["solo12", "bolt", "no_such_robot"], specs=tmp_path)
    assert plan.by_name and [spec for _, spec in plan.pairs] == [
        tmp_path / "solo12.symmetry.yaml", tmp_path / "bolt.symmetry.yaml", tmp_path / "no_such_robot.symmetry.yaml"]
    seen = []
    run = run_checks(plan, lambda done, total: seen.append((done, total)))
    assert seen == [(0, 3), (1, 3), (2, 3), (3, 3)]
    assert [r.robot for r in run.results] == ["solo12"] and run.results[0].holds
    assert run.results[0].spec == str(tmp_path / "solo12.symmetry.yaml")
    (bolt, missing), (other, refused) = run.errors
    assert bolt == "bolt" and isinstance(missing, MissingSpec) and missing.refusal is None
    assert "record one with: identify('bolt')" in str(missing)
    assert other == "no_such_robot" and isinstance(refused, MissingSpec) and isinstance(refused.refusal, MorphoidError)


def test_one_spec_is_loaded_once_and_named_in_every_result():
    plan = plan_checks(["solo12"], SOLO12)
    assert not plan.by_name and plan.expected is not None
    run = run_checks(plan)
    assert not run.errors and run.results[0].spec == str(SOLO12) and run.results[0].holds


def test_globs_expand_sorted_and_a_description_is_named_by_its_stem(tmp_path):
    for name in ("b.urdf", "a.urdf"):
        (tmp_path / name).write_text("<robot/>")
    assert expand_robots([str(tmp_path / "*.urdf"), str(tmp_path / "a.urdf")]) == [
        str(tmp_path / "a.urdf"), str(tmp_path / "b.urdf")]
    with pytest.raises(UsageError, match="no file matches"):
        expand_robots([str(tmp_path / "*.xml")])
    assert spec_name("urdf/solo12.urdf.xacro") == "solo12"


def test_refusals_name_parameters_and_the_cli_words_them_as_flags(tmp_path):
    config = tmp_path / "solo.yaml"
    config.write_text(yaml.safe_dump(morphosymm_config(SymmetryGroup.load(SOLO12)).document))
    cases = [
        (lambda: plan_checks(["solo12"], SOLO12, fixed_base=True),
         "--fixed-base: the spec of solo12 records a floating base; drop --fixed-base, or make a spec with "
         "morphoid identify ROBOT --fixed-base"),
        (lambda: plan_checks(["solo12"], config, expect_group="K4"),
         "--spec with a MorphoSymm config checks its own group_label; drop --expect-group / --min-order"),
        (lambda: plan_checks(["solo12"], config, fixed_base=True),
         "--fixed-base: a MorphoSymm config says its base itself (fix_base); drop --fixed-base"),
    ]
    for call, flags in cases:
        with pytest.raises(UsageError) as raised:
            call()
        assert not FLAG.findall(str(raised.value)), str(raised.value)
        assert cli_wording(str(raised.value)) == flags
