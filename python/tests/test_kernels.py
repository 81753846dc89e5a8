"""Every kernel from Python equals the C++ RobotModel bit for bit; batched equals looped."""

import numpy as np
import pytest

import recoverdyn
from conftest import reference, states

# Committed kernels: a fixed planar arm, a free-floating planar one, a spatial arm, a tree of two
# arms with named end effectors, flexible joints (paper 2).
ROBOTS = ["pd1991_fixed_2link", "pd1991_free_floating", "iiwa7_fixed", "dual_arm_free_floating", "np2015_flexible_planar"]

# kernel -> (arguments, applies to the robot)
KERNELS = {
    "mass_matrix": ("q", lambda r: True),
    "bias": ("q qd", lambda r: True),
    "gravity": ("q", lambda r: True),
    "nonlinear_effects": ("q qd", lambda r: True),
    "inverse_dynamics": ("q qd x", lambda r: True),
    "forward_dynamics": ("q qd x", lambda r: True),
    "spring_force": ("q", lambda r: True),
    "damping_force": ("qd", lambda r: True),
    "kinetic_energy": ("q qd", lambda r: True),
    "potential_energy": ("q", lambda r: True),
    "base_velocity": ("q qd", lambda r: r.base == "free_floating"),
    "end_effector": ("q", lambda r: True),
    "link_origins": ("q", lambda r: True),
    "end_effectors": ("q", lambda r: bool(r.end_effector_names)),
    "end_effectors_jacobian": ("q", lambda r: bool(r.end_effector_names)),
    "generalized_jacobian": ("q", lambda r: r.base == "free_floating"),
    "end_effectors_generalized_jacobian": ("q", lambda r: r.base == "free_floating" and bool(r.end_effector_names)),
    "inverse_dynamics_derivatives": ("q qd x", lambda r: True),
    "forward_dynamics_derivatives": ("q qd x", lambda r: True),
}


def flat(result, n):
    """A kernel's result as one row of values per state, in the reference's order."""
    if isinstance(result, dict):
        result = tuple(result.values())
    if isinstance(result, tuple):
        return np.hstack([np.reshape(r, (n, -1)) for r in result])
    return np.reshape(result, (n, -1))


def call(robot, kernel, q, qd, x, **kw):
    args = {"q": q, "qd": qd, "x": x}
    return getattr(robot, kernel)(*[args[a] for a in KERNELS[kernel][0].split()], **kw)


@pytest.mark.parametrize("name", ROBOTS)
def test_every_kernel_equals_the_cpp_model_bit_for_bit(name):
    robot = recoverdyn.load(name)
    q, qd, x = states(robot, 6)
    for kernel, (_, applies) in KERNELS.items():
        if not applies(robot):
            continue
        batched = call(robot, kernel, q, qd, x, threads=2)
        expected = reference(name, kernel, q, qd, x)
        assert np.array_equal(flat(batched, len(q)), expected), kernel
        looped = np.vstack([flat(call(robot, kernel, q[k], qd[k], x[k]), 1) for k in range(len(q))])
        assert np.array_equal(looped, expected), kernel


def test_flexible_joints_and_overlays():
    robot = recoverdyn.load("np2015_flexible_planar")
    assert robot.motor_count == 2 and robot.motor_input().shape == (robot.dof, 2)
    q, qd, _ = states(robot, 3)
    assert np.any(robot.spring_force(q) != 0) and np.any(robot.damping_force(qd) != 0)
    ur5 = recoverdyn.load("robots/ur5_free_floating.yaml")  # an overlay of robots/ur5.urdf, built in by name
    assert ur5.builtin and ur5.name == "ur5_free_floating" and ur5.base == "free_floating" and ur5.dof == 6


def test_jacobian_kernel_equals_the_table():
    robot = recoverdyn.load("iiwa7_fixed")
    q, qd, x = states(robot, 4)
    assert np.array_equal(robot.jacobian(q).reshape(4, -1), reference("iiwa7_fixed", "jacobian", q, qd, x))


def test_shapes():
    robot = recoverdyn.load("robots/iiwa7_fixed.yaml")
    n = robot.dof
    assert n == 7 and robot.coordinates == ["q%d" % k for k in range(1, 8)]
    q, qd, x = states(robot, 3)
    assert robot.mass_matrix(q[0]).shape == (n, n)
    assert robot.mass_matrix(q).shape == (3, n, n)
    assert robot.inverse_dynamics(q, qd, x).shape == (3, n)
    assert isinstance(robot.kinetic_energy(q[0], qd[0]), float)
    assert robot.kinetic_energy(q, qd).shape == (3,)
    assert robot.end_effector(q).shape == (3, 3)
    d = robot.inverse_dynamics_derivatives(q, qd, x)
    assert d["dtau_dq"].shape == (3, n, n) and d["tau"].shape == (3, n)
    assert robot.mass_matrix(np.zeros((0, n))).shape == (0, n, n)


def test_threads_split_a_batch_without_changing_a_bit():
    robot = recoverdyn.load("iiwa7_fixed")
    q, qd, x = states(robot, 2000)
    one = robot.inverse_dynamics(q, qd, x, threads=1)
    for threads in (None, 0, 2, 3, 7):
        assert np.array_equal(robot.inverse_dynamics(q, qd, x, threads=threads), one)
    assert np.array_equal(robot.mass_matrix(q, threads=4), robot.mass_matrix(q, threads=1))


def test_contiguous_float64_is_read_in_place():
    from recoverdyn import _core
    q = np.zeros((4, 2))
    assert _core._reads_in_place(q, 2) and _core._reads_in_place(q[1], 2) and _core._reads_in_place(q[1:3], 2)
    assert not _core._reads_in_place(np.asfortranarray(q), 2)
    assert not _core._reads_in_place(q.astype(np.float32), 2)
    assert not _core._reads_in_place(q.tolist(), 2)
    readonly = np.zeros(2)
    readonly.flags.writeable = False
    assert _core._reads_in_place(readonly, 2)


def test_inputs_other_than_contiguous_float64_are_converted():
    robot = recoverdyn.load("pd1991_fixed_2link")
    q = np.array([[0.1, 0.2], [0.3, 0.4]])
    expected = robot.mass_matrix(q)
    assert np.array_equal(robot.mass_matrix(np.asfortranarray(q)), expected)
    assert np.array_equal(robot.mass_matrix(q.tolist()), expected)
    assert np.array_equal(robot.mass_matrix(np.array([[0, 1]], dtype=np.int32)), robot.mass_matrix(np.array([[0.0, 1.0]])))
    wide = np.zeros((2, 4))
    wide[:, ::2] = q
    assert np.array_equal(robot.mass_matrix(wide[:, ::2]), expected)


def test_parameter_changes_take_effect():
    robot = recoverdyn.load("pd1991_fixed_2link")
    q, qd, x = states(robot, 3)
    before = robot.mass_matrix(q)
    assert robot.parameters["l2"] == 0.5 and len(robot.parameters) == 8 and "m1" in robot.parameters
    robot.parameters["l2"] = 0.0
    assert robot.parameters["l2"] == 0.0
    after = robot.mass_matrix(q)
    assert not np.array_equal(before, after)
    assert np.array_equal(after.reshape(3, -1), reference("pd1991_fixed_2link", "mass_matrix", q, qd, x, {"l2": 0.0}))
    robot.parameters = {"l2": 0.25, "m2": 1}
    assert np.array_equal(robot.inverse_dynamics(q, qd, x),
                          reference("pd1991_fixed_2link", "inverse_dynamics", q, qd, x, {"l2": 0.25, "m2": 1.0}))
    robot.parameters.reset()
    assert np.array_equal(robot.mass_matrix(q), before)
    assert dict(robot.parameters) == robot.parameters.defaults()
    other = recoverdyn.load("pd1991_fixed_2link")
    robot.parameters["l2"] = 0.0
    assert np.array_equal(other.mass_matrix(q), before)  # each loaded robot has its own values


def test_errors_name_the_argument():
    robot = recoverdyn.load("pd1991_fixed_2link")
    q = np.zeros((3, 2))
    cases = [
        (lambda: robot.mass_matrix(np.zeros(3)), "q: expected shape (2,) or (N, 2), got (3,)"),
        (lambda: robot.mass_matrix(np.zeros((2, 2, 2))), "q: expected shape (2,) or (N, 2), got (2, 2, 2)"),
        (lambda: robot.mass_matrix(np.zeros(2, dtype=complex)), "q: expected a float64 array, got dtype complex128"),
        (lambda: robot.mass_matrix(["a", "b"]), "q: expected a float64 array, got dtype <U1"),
        (lambda: robot.bias(q, np.zeros((2, 2))), "qd: expected the shape of q (3 rows), got 2 rows"),
        (lambda: robot.bias(q, np.zeros(2)), "qd: expected the shape of q (3 rows), got one state"),
        (lambda: robot.mass_matrix(np.array([[0.0, np.nan]])), "q: non-finite value nan at [0, 1]"),
        (lambda: robot.inverse_dynamics(q, q, np.array([[0, 0], [0, 0], [np.inf, 0]])), "qdd: non-finite value inf at [2, 0]"),
        (lambda: robot.forward_dynamics(q[0], q[0], np.array([0, -np.inf])), "tau: non-finite value -inf at [1]"),
        (lambda: robot.mass_matrix(q, threads=-1), "threads: expected 0 (every core) or more, got -1"),
        (lambda: robot.base_velocity(q, q), "base_velocity: robot 'pd1991_fixed_2link' has no free-floating base"),
        (lambda: robot.end_effectors(q), "end_effectors: robot 'pd1991_fixed_2link' names no end effectors"),
    ]
    for run, message in cases:
        with pytest.raises(ValueError) as error:
            run()
        assert str(error.value) == message


def test_parameter_and_load_errors():
    robot = recoverdyn.load("pd1991_fixed_2link")
    with pytest.raises(KeyError) as error:
        robot.parameters["l9"] = 1.0
    assert isinstance(error.value, ValueError)
    assert str(error.value) == ("robot 'pd1991_fixed_2link' has no design parameter 'l9' "
                                "(parameters: l1, r1, m1, I1, l2, r2, m2, I2)")
    with pytest.raises(ValueError, match="parameters\\['l2'\\]: non-finite value nan"):
        robot.parameters["l2"] = float("nan")
    with pytest.raises(ValueError, match="no built-in robot of that name"):
        recoverdyn.load("no_such_robot")


def test_out_writes_into_a_preallocated_array():
    robot = recoverdyn.load("iiwa7_fixed")
    q, qd, x = states(robot, 50)
    H = np.empty((50, 7, 7))
    assert robot.mass_matrix(q, out=H) is H
    assert np.array_equal(H, robot.mass_matrix(q))
    tau = np.empty((50, 7))
    robot.inverse_dynamics(q, qd, x, out=tau, threads=2)
    assert np.array_equal(tau, robot.inverse_dynamics(q, qd, x))
    energy = np.empty(50)
    robot.kinetic_energy(q, qd, out=energy)
    assert np.array_equal(energy, robot.kinetic_energy(q, qd))
    with pytest.raises(ValueError) as error:
        robot.mass_matrix(q, out=np.empty((50, 7, 7), dtype=np.float32))
    assert str(error.value) == ("out: expected a writeable C-contiguous float64 array of shape (50, 7, 7), "
                                "got dtype float32 shape (50, 7, 7)")
    with pytest.raises(ValueError, match=r"out: expected a writeable C-contiguous float64 array of shape \(7, 7\)"):
        robot.mass_matrix(q[0], out=np.empty((7, 7))[:, ::-1])


def test_parameter_writes_during_batches_never_mix():
    import threading
    robot = recoverdyn.load("pd1991_fixed_2link")
    q = states(robot, 4000)[0]
    a = robot.mass_matrix(q)
    robot.parameters["l2"] = 0.0
    b = robot.mass_matrix(q)
    stop = threading.Event()

    def flip():
        while not stop.is_set():
            for value in (0.5, 0.0):
                robot.parameters["l2"] = value

    writer = threading.Thread(target=flip)
    writer.start()
    try:
        for _ in range(20):
            H = robot.mass_matrix(q, threads=2)
            assert np.array_equal(H, a) or np.array_equal(H, b)  # one value for the whole batch
            robot.parameters["l2"]
    finally:
        stop.set()
        writer.join()
