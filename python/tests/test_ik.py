"""Inverse kinematics: round trips for several shipped robots (closed form, free joint,
planar, search, numeric), nearest ordering, singular and unreachable poses, and input checking."""

import numpy as np
import pytest

import kinc
from conftest import chain, random_configurations, robot_path, same_configuration

# A solution's pose matches the target to this (kinc accepts a task error of at most 1e-10).
POSE_TOLERANCE = 1e-9


def task_error(c, q, pose):
    """The largest difference between the entries of fk(q) and `pose`."""
    return np.max(np.abs(c.fk(q) - pose))


@pytest.mark.parametrize(
    "name", ["ur5e.yaml", "irb2400.yaml", "kr6r900_2.yaml", "puma560.yaml", "stanford.yaml"]
)
def test_round_trips_of_six_joint_arms(name):
    c = chain(name)
    recovered = 0
    qs = random_configurations(c, 300, 4)
    for q in qs:
        pose = c.fk(q)
        solutions = c.ik(pose)
        assert solutions.q.shape == (len(solutions), 6) and solutions.q.dtype == np.float64
        assert solutions.singular.shape == (len(solutions),) and solutions.singular.dtype == bool
        for s in solutions.q:
            assert task_error(c, s, pose) < POSE_TOLERANCE
            assert np.all(s >= c.lower) and np.all(s <= c.upper)
        recovered += any(same_configuration(c, s, q, 1e-7) for s in solutions.q)
    # Random configurations are regular: the source is always among the solutions.
    assert recovered == len(qs)


def test_panda_with_its_free_joint():
    panda = chain("panda.yaml")
    f = panda.joint_names.index(panda.free_joint)
    for q in random_configurations(panda, 200, 5):
        pose = panda.fk(q)
        solutions = panda.ik(pose, free=q[f])
        for s in solutions.q:
            assert task_error(panda, s, pose) < POSE_TOLERANCE
            assert s[f] == pytest.approx(q[f], abs=1e-12)  # the free joint is held
        assert any(same_configuration(panda, s, q, 1e-7) for s in solutions.q)
        # Without free=, the free joint's value comes from the seed.
        seeded = panda.ik(pose, nearest=q)
        assert same_configuration(panda, seeded.q[0], q, 1e-7)


def test_free_joint_errors(ur5e):
    panda = chain("panda.yaml")
    pose = panda.fk(np.zeros(7) + 0.3)
    with pytest.raises(ValueError, match="free joint, `panda_joint7`"):
        panda.ik(pose)
    with pytest.raises(ValueError, match="finite"):
        panda.ik(pose, free=float("nan"))
    with pytest.raises(ValueError, match="has no free joint"):
        ur5e.ik(ur5e.fk(np.zeros(6)), free=0.1)


def test_planar_2r_has_both_elbows():
    planar = chain("planar_2r.yaml")
    pose = planar.fk([0.3, 1.2])
    solutions = planar.ik(pose)
    assert len(solutions) == 2
    elbows = sorted(solutions.q[:, 1])
    np.testing.assert_allclose(elbows, [-1.2, 1.2], atol=1e-12)
    # Elbow up and elbow down reach the same point; the planar task is the position.
    for s in solutions.q:
        np.testing.assert_allclose(planar.fk(s)[:2, 3], pose[:2, 3], atol=1e-12)


def test_search_chains_give_the_source_configuration():
    # The xArm 6's wrist is offset: no closed form, a one-dimensional search instead.
    xarm = chain("xarm6.yaml")
    assert xarm.ik_method == "search"
    recovered = 0
    configurations = random_configurations(xarm, 20, 6)
    for q in configurations:
        pose = xarm.fk(q)
        solutions = xarm.ik(pose)
        assert len(solutions) >= 1
        for s in solutions.q:
            assert task_error(xarm, s, pose) < POSE_TOLERANCE
        recovered += any(same_configuration(xarm, s, q, 1e-6) for s in solutions.q)
    # The search finds the configuration the pose came from (99.8% of 1000 in the Rust tests).
    assert recovered >= len(configurations) - 1


def test_numeric_chains_solve_too():
    # Roger's eye on the mobile base: a redundant planar chain, solved numerically.
    eye = kinc.load(robot_path("roger.yaml")).chain("world", "left_eye")
    assert eye.ik_method == "numeric"
    for q in random_configurations(eye, 3, 6):
        pose = eye.fk(q)
        solutions = eye.ik(pose)
        assert len(solutions) >= 1
        for s in solutions.q:
            np.testing.assert_allclose(eye.fk(s)[:2, 3], pose[:2, 3], atol=1e-9)


def test_nearest_orders_by_distance_and_picks_the_nearest_turn(ur5e):
    q = np.array([0.4, -1.1, 1.3, -0.6, 1.2, 0.3])
    pose = ur5e.fk(q)
    # The UR5e's joints turn ±2π: q and q with a joint a full turn away are the same pose.
    seed = q.copy()
    seed[0] -= 2 * np.pi
    seed[5] -= 2 * np.pi
    solutions = ur5e.ik(pose, nearest=seed)
    assert len(solutions) == 8
    np.testing.assert_allclose(solutions.q[0], seed, atol=1e-9)
    distances = np.linalg.norm(solutions.q - seed, axis=1)
    assert np.all(np.diff(distances) >= 0)
    # The same solutions as without a seed, up to full turns.
    unordered = ur5e.ik(pose)
    for s in solutions.q:
        assert any(same_configuration(ur5e, s, u, 1e-9) for u in unordered.q)
    with pytest.raises(ValueError, match=r"nearest must have shape \(6,\)"):
        ur5e.ik(pose, nearest=np.zeros(5))


def test_iteration_gives_pairs(ur5e):
    solutions = ur5e.ik(ur5e.fk(np.full(6, 0.4)))
    pairs = list(solutions)
    assert len(pairs) == len(solutions) > 0
    for (q, singular), row, flag in zip(pairs, solutions.q, solutions.singular):
        np.testing.assert_array_equal(q, row)
        assert singular == flag
    assert "Solutions" in repr(solutions)


def test_a_wrist_singularity_is_flagged(ur5e):
    # θ5 = 0 aligns the first and last wrist axes: a continuum of solutions, represented.
    q = np.array([0.3, -1.0, 1.2, -0.5, 0.0, 0.7])
    pose = ur5e.fk(q)
    solutions = ur5e.ik(pose)
    assert len(solutions) > 0
    assert solutions.singular.any()
    for s in solutions.q:
        assert task_error(ur5e, s, pose) < POSE_TOLERANCE


@pytest.mark.parametrize("name", ["ur5e.yaml", "irb2400.yaml", "panda.yaml", "planar_2r.yaml"])
def test_unreachable_poses_have_no_solutions(name):
    c = chain(name)
    pose = c.fk(np.zeros(c.dof))
    pose[0, 3] += 100.0
    free = {"free": 0.0} if c.free_joint else {}
    solutions = c.ik(pose, **free)
    assert len(solutions) == 0
    assert solutions.q.shape == (0, c.dof) and solutions.singular.shape == (0,)


def test_bad_poses_raise(ur5e):
    good = ur5e.fk(np.full(6, 0.2))
    with pytest.raises(ValueError, match=r"pose must have shape \(4, 4\), got \(3, 4\)"):
        ur5e.ik(good[:3])
    scaled = good.copy()
    scaled[:3, :3] *= 1.001
    with pytest.raises(ValueError, match="not orthonormal"):
        ur5e.ik(scaled)
    rounded = np.round(good, 4)
    with pytest.raises(ValueError, match="not orthonormal"):
        ur5e.ik(rounded)
    mirrored = good.copy()
    mirrored[:3, 0] *= -1
    with pytest.raises(ValueError, match="reflection"):
        ur5e.ik(mirrored)
    bottom = good.copy()
    bottom[3, 0] = 0.5
    with pytest.raises(ValueError, match="last row"):
        ur5e.ik(bottom)
    nan = good.copy()
    nan[1, 3] = np.nan
    with pytest.raises(ValueError, match=r"pose\[1, 3\] is NaN"):
        ur5e.ik(nan)
    with pytest.raises(TypeError, match="real numbers"):
        ur5e.ik(np.eye(4, dtype=complex))
    # Orthonormal to rounding is fine: kinc.POSE_TOLERANCE is 1e-9.
    assert kinc.POSE_TOLERANCE == 1e-9
    nudged = good.copy()
    nudged[0, 0] += 1e-12
    assert len(ur5e.ik(nudged)) > 0
