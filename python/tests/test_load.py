"""Loading robot files: located errors as text and as a list, warnings, chains and their
attributes."""

import warnings

import pytest

import kinc
from conftest import ROBOTS, corpus_path, robot_path


def test_a_bad_file_raises_located_diagnostics():
    path = corpus_path("urdf/unknown_child_link.urdf")
    with pytest.raises(kinc.RobotFileError) as caught:
        kinc.load(path)
    error = caught.value
    assert isinstance(error, ValueError)
    [d] = error.diagnostics
    assert d["severity"] == "error"
    assert d["code"] == "unknown-link"
    assert (d["line"], d["column"]) == (12, 18)  # as tests/corpus/expected.txt
    assert d["file"] == str(path)
    assert "gripper" in d["message"]
    assert d["hint"]
    # The text is the rustc-style report: code, location, the source line and a caret.
    assert "error[unknown-link]" in error.text
    assert f"--> {path}:12:18" in error.text
    assert '<child link="gripper"/>' in error.text
    assert str(error) == error.text.rstrip()


def test_several_errors_are_all_listed():
    path = corpus_path("yaml/bad_number.yaml")
    with pytest.raises(kinc.RobotFileError) as caught:
        kinc.load(path)
    codes = [d["code"] for d in caught.value.diagnostics]
    assert "bad-number" in codes
    for d in caught.value.diagnostics:
        assert set(d) == {"severity", "code", "message", "file", "line", "column", "hint"}
        assert d["line"] is not None and d["column"] is not None


def test_loads_names_the_text_in_diagnostics():
    text = "name: r\nlinks: [a, b]\njoints:\n  - {name: j, type: continuous, parent: a, child: c}\n"
    with pytest.raises(kinc.RobotFileError) as caught:
        kinc.loads(text, "arm.yaml")
    [d] = [d for d in caught.value.diagnostics if d["code"] == "unknown-link"]
    assert d["file"] == "arm.yaml" and d["line"] == 4
    assert "--> arm.yaml:4:" in caught.value.text


def test_loads_reads_urdf_by_name():
    urdf = """<robot name="r"><link name="a"/><link name="b"/>
      <joint name="j" type="continuous"><parent link="a"/><child link="b"/>
      <origin xyz="1 0 0"/></joint></robot>"""
    robot = kinc.loads(urdf, "r.urdf")
    assert robot.name == "r"
    assert robot.chain().dof == 1


def test_a_file_with_warnings_loads_and_warns():
    path = corpus_path("urdf/misspelled_element.urdf")
    with pytest.warns(kinc.RobotFileWarning, match="unknown-key"):
        robot = kinc.load(path)
    [w] = robot.warnings
    assert (w["severity"], w["code"], w["line"], w["column"]) == ("warning", "unknown-key", 9, 5)


def test_a_missing_file_is_an_os_error(tmp_path):
    missing = tmp_path / "no_such_robot.urdf"
    with pytest.raises(FileNotFoundError, match="no_such_robot.urdf"):
        kinc.load(missing)


def test_every_shipped_robot_loads_without_warnings():
    files = sorted(p for p in ROBOTS.iterdir() if p.suffix in (".yaml", ".urdf"))
    assert len(files) > 30
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for path in files:
            robot = kinc.load(path)
            assert robot.chain().dof >= 1, path


def test_chains_by_name_and_their_errors():
    robot = kinc.load(robot_path("ur5e.yaml"))
    chain = robot.chain("base_link", "tool0")
    assert (chain.base, chain.tip, chain.dof) == ("base_link", "tool0", 6)
    with pytest.raises(ValueError, match="did you mean `tool0`"):
        robot.chain("base_link", "tool1")
    with pytest.raises(ValueError, match="both base and tip"):
        robot.chain("base_link")


def test_chain_attributes(ur5e):
    assert ur5e.dof == 6
    assert ur5e.joint_names[0] == "shoulder_pan_joint"
    assert ur5e.lower.shape == ur5e.upper.shape == (6,)
    assert ur5e.lower.dtype == "float64"
    assert (ur5e.ik_class, ur5e.ik_method) == ("three-parallel", "closed-form")
    assert ur5e.free_joint is None and ur5e.ik_reason is None
    assert "ur5e" not in repr(ur5e) and "base_link:tool0" in repr(ur5e)

    panda = kinc.load(robot_path("panda.yaml")).chain()
    assert panda.dof == 7 and panda.free_joint == "panda_joint7"
    assert panda.ik_class.startswith("free-joint/")

    xarm = kinc.load(robot_path("xarm6.yaml")).chain()
    assert (xarm.ik_class, xarm.ik_method) == ("search/offset-wrist/reversed", "search")
    assert xarm.ik_reason is None  # solved by the search, not numerically

    planar = kinc.load(robot_path("planar_2r.yaml")).chain()
    assert planar.ik_class == "planar-RR"
    # Continuous joints have no limits.
    assert list(planar.lower) == [float("-inf")] * 2
