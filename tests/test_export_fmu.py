"""FMI 2.0 FMUs of mfm_sym models, checked with the real tools: fmpy validates and simulates them
(Model Exchange with CVode, Co-Simulation), libcosimpy (the Open Simulation Platform) runs the
Co-Simulation FMU under a scenario. References: mfm_sym's own simulate (the same Lie-group RK4 in
Co-Simulation; an independent integrator, CVode against RK4 at a finer step, for Model Exchange),
energy balances (the work of the motor torques, conservation without them) and SO(3)."""

from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from mfm_sym import derive, models  # noqa: E402
from mfm_sym.export import ExportError, export_fmu, interface_of  # noqa: E402
from mfm_sym.model import Model, Revolute  # noqa: E402
from mfm_sym.simulation import simulate  # noqa: E402

SHIP_STEP = 0.05  # the step of chapter 13's runs afloat
ARM_STEP = 0.01


@pytest.fixture(scope="module")
def ship(tmp_path_factory):
    dm = derive(models.ship_crane_at_sea())
    # without directional derivatives: differentiating the ship-crane takes a dozen seconds (the arm's and
    # the top's FMUs test them)
    path = export_fmu(dm, tmp_path_factory.mktemp("fmu") / "ship.fmu", step=SHIP_STEP, stop_time=60.0,
                      directional_derivatives=False)
    return dm, str(path)


@pytest.fixture(scope="module")
def arm(tmp_path_factory):
    dm = derive(models.two_link_arm())
    path = export_fmu(dm, tmp_path_factory.mktemp("fmu") / "arm.fmu", step=ARM_STEP)
    return dm, str(path)


@pytest.fixture(scope="module")
def top(tmp_path_factory):
    dm = derive(models.heavy_top())
    path = export_fmu(dm, tmp_path_factory.mktemp("fmu") / "top.fmu", initial={"roll1": 0.3, "omega1_3": 30.0})
    return dm, str(path)


# ------------------------------------------------------------------------------------ the FMU itself


def test_fmi2_fmus_validate_with_fmpy(ship, arm, top):
    for _, path in (ship, arm, top):
        assert validate_fmu(path) == []
        md = read_model_description(path, validate=True)
        assert md.fmiVersion == "2.0"
        assert md.modelExchange is not None and md.coSimulation is not None


def test_fmu_holds_sources_and_a_binary_but_no_python(arm):
    _, path = arm
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        assert {"modelDescription.xml", "sources/model.c", "sources/config.h", "sources/common.h",
                "sources/fmi2.c", "binaries/linux64/mfm_two_link_arm.so"} <= names
        assert not any(n.endswith(".py") for n in names)
        assert b"mfm_two_link_arm_rhs" in z.read("sources/model.c")


def test_sources_build_alone_with_the_c_compiler(arm, tmp_path):
    """The sources in the FMU are complete: they build on their own, free of warnings."""
    from mfm_sym.numeric.build import find_compiler

    _, path = arm
    with zipfile.ZipFile(path) as z:
        z.extractall(tmp_path)
    src = tmp_path / "sources"
    out = subprocess.run([*find_compiler(), "-std=c99", "-Wall", "-Wextra", "-Werror", "-fPIC", "-shared",
                          "-fvisibility=hidden", f"-I{src}",
                          str(src / "fmi2.c"), "-o", str(tmp_path / "x.so"), "-lm"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr


def test_variables_parameters_inputs_states_outputs(arm, ship):
    dm, path = arm
    md = read_model_description(path)
    v = {x.name: x for x in md.modelVariables}
    defaults = models.default_parameters("two_link_arm")
    for name in dm.parameters:
        assert float(v[name].start) == defaults[name]
    assert v["tau1"].causality == v["tau2"].causality == "input"
    assert v["m1"].causality == "parameter" and v["m1"].variability == "fixed"  # in M*
    assert v["g"].variability == "tunable"  # only the forcing reads it
    states = [d.variable.name for d in md.derivatives]
    assert states == ["der(theta1)", "der(theta2)", "der(theta1_dot)", "der(theta2_dot)"]
    assert [d.variable.derivative.name for d in md.derivatives] == ["theta1", "theta2", "theta1_dot", "theta2_dot"]
    outs = [o.variable.name for o in md.outputs]
    assert outs == ["theta1.angle", "theta1.rate", "theta2.angle", "theta2.rate", "energy.kinetic",
                    "energy.potential", "energy.total"]
    assert float(v["solver.internal_step"].start) == ARM_STEP
    # the ship: position and roll/pitch/yaw of the free hull, the prescribed crane and boom joints
    md = read_model_description(ship[1])
    outs = [o.variable.name for o in md.outputs]
    assert outs[:10] == ["ship.x1", "ship.x2", "ship.x3", "ship.roll", "ship.pitch", "ship.yaw", "phi.angle",
                         "phi.rate", "xi.angle", "xi.rate"]
    v = {x.name: x for x in md.modelVariables}
    assert float(v["GMt"].start) == models.default_parameters("ship_crane_at_sea")["GMt"]
    assert not [x for x in md.modelVariables if x.causality == "input"]  # no motors: the joints are prescribed


# ------------------------------------------------------------------------------------ directional derivatives


def _me_instance(path):
    from fmpy import extract, instantiate_fmu

    md = read_model_description(path)
    fmu = instantiate_fmu(extract(path), md, fmi_type="ModelExchange")
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.enterContinuousTimeMode()
    return md, fmu


def _derivatives_and_outputs(md, fmu, x, w=None):
    import ctypes

    states = [d.variable.derivative.valueReference for d in md.derivatives]
    fmu.setContinuousStates((ctypes.c_double * len(states))(*x), len(states))
    if w is not None:
        fmu.setReal([v.valueReference for v in md.modelVariables if v.causality == "input"], list(w))
    unknowns = [d.variable.valueReference for d in md.derivatives] + [o.variable.valueReference for o in md.outputs]
    return np.array(fmu.getReal(unknowns))


@pytest.mark.parametrize("which", ["arm", "top"])
def test_directional_derivatives_equal_central_differences(which, arm, top):
    """Of every state derivative and output, along random seeds of the states and of the inputs."""
    _, path = {"arm": arm, "top": top}[which]
    md, fmu = _me_instance(path)
    assert md.modelExchange.providesDirectionalDerivative
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    inputs = [v.valueReference for v in md.modelVariables if v.causality == "input"]
    unknowns = [d.variable.valueReference for d in md.derivatives] + [o.variable.valueReference for o in md.outputs]
    rng = np.random.default_rng(7)
    x = np.array(fmu.getReal(states)) + 0.1 * rng.standard_normal(len(states)) * (which == "arm")
    w = np.array(fmu.getReal(inputs)) + rng.standard_normal(len(inputs)) if inputs else None
    _derivatives_and_outputs(md, fmu, x, w)
    h = 1e-6
    for _ in range(3):
        s = rng.standard_normal(len(states))
        J = np.array(fmu.getDirectionalDerivative(unknowns, states, list(s)))
        fd = (_derivatives_and_outputs(md, fmu, x + h * s, w) - _derivatives_and_outputs(md, fmu, x - h * s, w)) / (2 * h)
        _derivatives_and_outputs(md, fmu, x, w)
        assert np.abs(J - fd).max() <= 1e-6 * max(1.0, np.abs(J).max())
        if inputs:
            sw = rng.standard_normal(len(inputs))
            J = np.array(fmu.getDirectionalDerivative(unknowns, inputs, list(sw)))
            fd = (_derivatives_and_outputs(md, fmu, x, w + h * sw) - _derivatives_and_outputs(md, fmu, x, w - h * sw)) / (2 * h)
            _derivatives_and_outputs(md, fmu, x, w)
            assert np.abs(J - fd).max() <= 1e-6 * max(1.0, np.abs(J).max())
    fmu.terminate()
    fmu.freeInstance()


def test_directional_derivatives_equal_linearize_in_tangent_coordinates(top, arm):
    """The FMU's flat Jacobian contracted with vec(R ẽ_k) is DerivedModel.linearize's tangent Jacobian."""
    dm, path = top
    md, fmu = _me_instance(path)
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    ders = [d.variable.valueReference for d in md.derivatives]
    x = np.array(fmu.getReal(states))
    q, u = x[:9], x[9:]
    p = models.default_parameters("heavy_top")
    A, _ = dm.linearize(q, u, p)
    R = q.reshape(3, 3)
    for k in range(3):
        e = np.zeros(3)
        e[k] = 1.0
        E = np.array([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]])
        seed = np.concatenate([(R @ E).reshape(-1), np.zeros(3)])
        col = np.array(fmu.getDirectionalDerivative(ders[9:], states, list(seed)))
        assert np.allclose(col, A[3:, k], rtol=1e-10, atol=1e-10 * np.abs(A).max())
    for k in range(3):  # the omega columns
        seed = np.zeros(12)
        seed[9 + k] = 1.0
        col = np.array(fmu.getDirectionalDerivative(ders[9:], states, list(seed)))
        assert np.allclose(col, A[3:, 3 + k], rtol=1e-10, atol=1e-10 * np.abs(A).max())
    fmu.terminate()
    fmu.freeInstance()
    # the arm: no rotation, so the Jacobians are the same matrices
    dm, path = arm
    md, fmu = _me_instance(path)
    x0 = np.array([0.4, -0.2, 0.3, 0.1])
    _derivatives_and_outputs(md, fmu, x0, [0.5, -0.25])
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    ders = [d.variable.valueReference for d in md.derivatives]
    inputs = [md.modelVariables[[v.name for v in md.modelVariables].index(n)].valueReference for n in ("tau1", "tau2")]
    A, B = dm.linearize(x0[:2], x0[2:], models.default_parameters("two_link_arm"), inputs=[0.5, -0.25])
    for k in range(4):
        col = np.array(fmu.getDirectionalDerivative(ders, states, list(np.eye(4)[k])))
        assert np.allclose(col, A[:, k], rtol=1e-10, atol=1e-12)
    for k in range(2):
        col = np.array(fmu.getDirectionalDerivative(ders, inputs, list(np.eye(2)[k])))
        assert np.allclose(col, B[:, k], rtol=1e-10, atol=1e-12)
    fmu.terminate()
    fmu.freeInstance()


# ------------------------------------------------------------------------------------ the ship at sea

SHIP_OUT = ["ship.x1", "ship.x3", "ship.roll", "ship.pitch", "ship.yaw", "omega1_1", "xdot1_3", "phi.angle",
            "xi.rate", "energy.total"]


def _reference_columns(res, t):
    """Columns of a SimulationResult at the times t (which are on its grid)."""
    k = np.searchsorted(res.t, np.asarray(t) - 1e-9)
    assert np.allclose(res.t[k], t, atol=1e-9, rtol=0)
    rpy = res.roll_pitch_yaw(1)[k]
    cols = {"ship.x1": res["x1_1"][k], "ship.x3": res["x1_3"][k], "ship.roll": rpy[:, 0], "ship.pitch": rpy[:, 1],
            "ship.yaw": rpy[:, 2], "omega1_1": res["omega1_1"][k], "xdot1_3": res["xdot1_3"][k],
            "energy.total": res.E[k]}
    return cols


def test_ship_at_sea_co_simulation_is_the_lie_group_rk4_over_60_s(ship):
    dm, path = ship
    p = models.default_parameters("ship_crane_at_sea")
    cs = simulate_fmu(path, stop_time=60.0, output_interval=0.5, output=SHIP_OUT)
    ref = simulate(dm, 60.0, SHIP_STEP, "lie-rk4", p, backend="c")
    cols = _reference_columns(ref, cs["time"])
    for name, r in cols.items():
        scale = max(1.0, float(np.abs(r).max())) if name == "energy.total" else 1.0
        assert np.abs(cs[name] - r).max() <= 1e-9 * scale, name
    assert np.abs(cs["ship.roll"]).max() > 1e-3  # the crane really rolls the ship
    # prescribed joints: phi = phi_rate t, xi' = A (2 pi / T) cos(2 pi t / T)
    assert np.allclose(cs["phi.angle"], p["phi_rate"] * cs["time"], atol=1e-12)
    w = 2 * np.pi / p["T_boom"]
    assert np.allclose(cs["xi.rate"], p["A"] * w * np.cos(w * cs["time"]), atol=1e-12)


def test_ship_at_sea_model_exchange_with_cvode_equals_simulate_to_1e6_over_60_s(ship):
    dm, path = ship
    p = models.default_parameters("ship_crane_at_sea")
    me = simulate_fmu(path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-12, stop_time=60.0,
                      output_interval=0.5, output=SHIP_OUT + ["R1_11", "R1_12", "R1_13", "R1_21", "R1_22", "R1_23",
                                                             "R1_31", "R1_32", "R1_33"])
    ref = simulate(dm, 60.0, 0.005, "lie-rk4", p, backend="c")  # RK4 error ~1e-9 at this step
    cols = _reference_columns(ref, me["time"])
    for name, r in cols.items():
        if name != "energy.total":
            assert np.abs(me[name] - r).max() <= 1e-6, name
    assert np.abs(me["energy.total"] - cols["energy.total"]).max() <= 1e-6 * np.abs(cols["energy.total"]).max()
    R = np.stack([me[f"R1_{i}{j}"] for i in (1, 2, 3) for j in (1, 2, 3)], axis=-1).reshape(-1, 3, 3)
    err = np.abs(np.einsum("nki,nkj->nij", R, R) - np.eye(3)).max()
    assert err <= 1.1e-10


def test_model_exchange_projects_R_onto_SO3_at_step_events(top):
    """A loose CVode tolerance lets R drift off SO(3); the FMU's step events project it back."""
    _, path = top
    names = [f"R1_{i}{j}" for i in (1, 2, 3) for j in (1, 2, 3)]
    me = simulate_fmu(path, fmi_type="ModelExchange", relative_tolerance=1e-5, stop_time=5.0, output_interval=0.01,
                      output=names + ["energy.total"], record_events=True)
    R = np.stack([me[n] for n in names], axis=-1).reshape(-1, 3, 3)
    err = np.abs(np.einsum("nki,nkj->nij", R, R) - np.eye(3)).max(axis=(1, 2))
    # recorded twice at each step event: before (drifted off SO(3)) and after the projection
    before, after = err[1::2], err[2::2]
    assert before.max() > 1e-8
    assert after.max() <= 1e-14
    assert len(me["time"]) == 2 * 500 + 1
    # and the heavy top still conserves its energy (no damping): to CVode's tolerance
    E = me["energy.total"]
    assert np.abs(E - E[0]).max() <= 1e-3 * abs(E[0])


# ------------------------------------------------------------------------------------ the arm and its inputs

SEGMENTS = [(0.0, 1.0, 0.5, 0.0), (1.0, 2.0, -0.3, 0.0), (2.0, 3.0, -0.3, 0.2)]  # (t0, t1, tau1, tau2)
ARM_OUT = ["theta1.angle", "theta2.angle", "theta1.rate", "theta2.rate", "energy.total"]


def _signal():
    rows = []
    for a, b, t1, t2 in SEGMENTS:
        rows += [(a, t1, t2), (b, t1, t2)]
    return np.array(rows, dtype=[("time", float), ("tau1", float), ("tau2", float)])


def _arm_reference(dm, method, dt, **kw):
    """simulate() segment by segment, the torques constant on each (as the FMU holds its inputs)."""
    p = models.default_parameters("two_link_arm")
    q, u = np.array([1.0, 0.5]), np.zeros(2)
    ts, cols = [], []
    for a, b, t1, t2 in SEGMENTS:
        res = simulate(dm, b, dt, method, {**p, "tau1": t1, "tau2": t2}, (q, u), t_start=a, **kw)
        q, u = res.q[-1], res.u[-1]
        keep = slice(0 if not ts else 1, None)
        ts.append(res.t[keep])
        cols.append(np.column_stack([res.q[keep], res.u[keep], res.E[keep]]))
    return np.concatenate(ts), np.concatenate(cols)


def test_arm_driven_by_an_fmpy_input_signal_co_simulation(arm):
    dm, path = arm
    cs = simulate_fmu(path, stop_time=3.0, output_interval=0.1, input=_signal(), output=ARM_OUT,
                      start_values={"theta1": 1.0, "theta2": 0.5})
    t, ref = _arm_reference(dm, "lie-rk4", ARM_STEP, backend="c")
    k = np.searchsorted(t, cs["time"] - 1e-9)
    for j, name in enumerate(ARM_OUT):
        assert np.abs(cs[name] - ref[k, j]).max() <= 1e-10, name


def test_arm_driven_by_an_fmpy_input_signal_model_exchange(arm):
    dm, path = arm
    me = simulate_fmu(path, fmi_type="ModelExchange", relative_tolerance=1e-12, stop_time=3.0, output_interval=0.1,
                      input=_signal(), output=ARM_OUT, start_values={"theta1": 1.0, "theta2": 0.5})
    t, ref = _arm_reference(dm, "rk4", 0.001, backend="c")
    k = np.searchsorted(t, me["time"] - 1e-9)
    for j, name in enumerate(ARM_OUT):
        assert np.abs(me[name] - ref[k, j]).max() <= 1e-6, name


def test_arm_energy_changes_by_the_work_of_the_torque_inputs(arm):
    """dE/dt = tau1 theta1' + tau2 theta2' (theta2 relative to link 1): the inputs are the torques that the
    power bonds of OspModelDescription.xml pair with the joint rates."""
    _, path = arm
    tau1, tau2 = 0.7, -0.4
    cs = simulate_fmu(path, stop_time=2.0, output_interval=0.001, output=ARM_OUT,
                      start_values={"theta1": 1.0, "theta2": 0.5, "tau1": tau1, "tau2": tau2})
    power = tau1 * cs["theta1.rate"] + tau2 * cs["theta2.rate"]
    work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(cs["time"]))])
    E = cs["energy.total"]
    assert np.abs(E - E[0] - work).max() <= 1e-5
    assert np.abs(work).max() > 0.1


# ------------------------------------------------------------------------------------ the Open Simulation Platform


def test_osp_model_description_bonds_each_motor_torque_with_its_joint_rate(arm):
    _, path = arm
    with zipfile.ZipFile(path) as z:
        root = ET.fromstring(z.read("extra/OspModelDescription.xml"))
    ns = {"o": "https://open-simulation-platform.com/OspModelDescription/1.0.0"}
    names = {v.name for v in read_model_description(path).modelVariables}
    ports = root.findall("o:VariableGroups/o:AngularMechanicalPort", ns)
    bonds = [(p.find("o:Torque/o:Variable", ns).get("ref"), p.find("o:AngularVelocity/o:Variable", ns).get("ref"))
             for p in ports]
    assert bonds == [("tau1", "theta1.rate"), ("tau2", "theta2.rate")]
    assert {r for b in bonds for r in b} <= names
    # the ship-crane: the crane's and boom's motors bonded with the slew and luffing rates, the wave loads
    # (inputs of the model too) listed apart
    from mfm_sym.export import osp_model_description

    root = ET.fromstring(osp_model_description(interface_of(derive(models.ship_crane()))))
    ports = root.findall("o:VariableGroups/o:AngularMechanicalPort", ns)
    assert [(p.find("o:Torque/o:Variable", ns).get("ref"), p.find("o:AngularVelocity/o:Variable", ns).get("ref"))
            for p in ports] == [("Mc", "phi.rate"), ("Mb", "xi.rate")]
    generic = root.find("o:VariableGroups/o:Generic", ns)
    assert [v.get("ref") for v in generic] == ["Fw1", "Fw2", "Fw3", "Mw1", "Mw2", "Mw3"]


def test_libcosim_runs_the_co_simulation_fmu_with_a_scenario_equal_to_fmpy(arm, tmp_path):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    _, path = arm
    log_output_level(CosimLogLevel.ERROR)
    vr = {v.name: v.valueReference for v in read_model_description(path).modelVariables}
    scenario = {"description": "the motor torques of the arm, stepped", "defaults": {"model": "arm",
                                                                                     "action": "override"},
                "events": [{"time": 0.0, "variable": "tau1", "value": 0.5},
                           {"time": 1.0, "variable": "tau1", "value": -0.3},
                           {"time": 2.0, "variable": "tau2", "value": 0.2}],
                "end": 3.0}
    (tmp_path / "scenario.json").write_text(json.dumps(scenario))
    h = 0.01
    ex = CosimExecution.from_step_size(int(round(h * 1e9)))
    idx = ex.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name="arm"))
    ex.real_initial_value(idx, vr["theta1"], 1.0)
    ex.real_initial_value(idx, vr["theta2"], 0.5)
    observer = CosimObserver.create_time_series()
    ex.add_observer(observer)
    manipulator = CosimManipulator.create_scenario_manager()
    ex.add_manipulator(manipulator)
    for name in ARM_OUT:
        observer.start_time_series(idx, vr[name], CosimVariableType.REAL)
    assert ex.load_scenario(manipulator, str(tmp_path / "scenario.json"))
    assert ex.simulate_until(int(round(3.0 * 1e9)))
    osp = {}
    for name in ARM_OUT:
        times, _, values = observer.time_series_real_samples(idx, vr[name], from_step=0, sample_count=400)
        osp[name] = np.array(values)
        osp["time"] = np.array(times) * 1e-9
    assert len(osp["time"]) == 300
    ref = simulate_fmu(path, stop_time=3.0, output_interval=h, input=_signal(), output=ARM_OUT,
                       start_values={"theta1": 1.0, "theta2": 0.5})
    k = np.searchsorted(ref["time"], osp["time"] - 1e-12)
    assert np.allclose(ref["time"][k], osp["time"], atol=1e-12, rtol=0)
    for name in ARM_OUT:
        assert np.abs(ref[name][k] - osp[name]).max() <= 1e-12, name
    assert np.abs(osp["theta1.rate"]).max() > 0.1


def test_libcosim_loads_the_fmus_without_an_error_from_the_fmi_library(arm, top):
    """libcosim reads modelDescription.xml with the FMI Library, which logs what it finds wrong."""
    code = ("import sys\nfrom libcosimpy.CosimExecution import CosimExecution\n"
            "from libcosimpy.CosimSlave import CosimLocalSlave\n"
            "ex = CosimExecution.from_step_size(10 ** 7)\n"
            "for i, path in enumerate(sys.argv[1:]):\n"
            "    assert ex.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name=f'm{i}')) == i\n")
    r = subprocess.run([sys.executable, "-c", code, arm[1], top[1]], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    log = r.stdout + r.stderr
    assert "[error]" not in log and "[warning]" not in log, log


# ------------------------------------------------------------------------------------ bad options


def test_bad_options_give_one_clear_error(tmp_path):
    dm = derive(models.two_link_arm())
    with pytest.raises(ExportError, match=r"unknown parameter\(s\) zz"):
        export_fmu(dm, tmp_path / "a.fmu", parameters={"zz": 1.0})
    with pytest.raises(ExportError, match=r"input\(s\) nope are not parameters"):
        export_fmu(dm, tmp_path / "a.fmu", inputs=["nope"])
    with pytest.raises(ExportError, match="fmi_version must be 2 or 3"):
        export_fmu(dm, tmp_path / "a.fmu", fmi_version=1)
    with pytest.raises(ExportError, match="kind must be one of"):
        export_fmu(dm, tmp_path / "a.fmu", kind="xx")
    with pytest.raises(ExportError, match="ends in .fmu"):
        export_fmu(dm, tmp_path / "a.zip")
    with pytest.raises(ExportError, match="internal step"):
        export_fmu(dm, tmp_path / "a.fmu", step=0.0)
    with pytest.raises(ExportError, match="phi_rate cannot be an input"):
        interface_of(derive(models.ship_crane_at_sea()), inputs=["phi_rate"])
    # a model without defaults: every parameter is named
    m = Model("bare", dim=2)
    m.add_body("bob", mass="m", inertia="J", joint=Revolute("theta"), cm_offset=(0, "-l"))
    with pytest.raises(ExportError, match=r"no value for parameter\(s\) m, J, l"):
        export_fmu(m, tmp_path / "b.fmu")
    # a model with nothing to integrate
    m = Model("all_prescribed", dim=2)
    m.add_body("bob", mass="m", inertia="J", joint=Revolute("theta"))
    m.prescribe("theta", rate=1, initial=0)
    with pytest.raises(ExportError, match="nothing to export"):
        export_fmu(m, tmp_path / "c.fmu", parameters={"m": 1.0, "J": 1.0})
    assert not list(tmp_path.iterdir())


def test_cli_export_fmu(tmp_path):
    from mfm_sym.cli import main

    out = tmp_path / "arm.fmu"
    assert main(["export", "fmu", "two_link_arm", "--out", str(out), "--param", "m1=2.5", "--osp", "-q"]) == 0
    assert validate_fmu(str(out)) == []
    v = {x.name: x for x in read_model_description(str(out)).modelVariables}
    assert float(v["m1"].start) == 2.5
    assert (tmp_path / "arm_OspModelDescription.xml").exists()
    r = subprocess.run([sys.executable, "-c", "from mfm_sym.cli import main; raise SystemExit(main())", "export",
                        "fmu", "two_link_arm", "--out", str(tmp_path / "x.fmu"), "--param", "zz=1"],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == ["mfm: error: --param: model 'two_link_arm' has no parameter(s) zz "
                                             "(parameters: m1, J1, l1, m2, J2, L1, l2, g, tau1, tau2)"]


TWO_LINKS_URDF = """<?xml version="1.0"?>
<robot name="two_links">
  <link name="base"/>
  <link name="arm1"><inertial><origin xyz="0 0 -0.5"/><mass value="2"/>
    <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.01"/></inertial></link>
  <link name="arm2"><inertial><origin xyz="0 0 -0.25"/><mass value="1"/>
    <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.02"/></inertial></link>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="arm1"/><axis xyz="0 1 0"/></joint>
  <joint name="elbow" type="revolute"><parent link="arm1"/><child link="arm2"/><origin xyz="0 0 -1"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
</robot>
"""


def test_cli_exports_a_model_file_and_a_urdf_and_one_interface_only(tmp_path, capfd):
    """MODEL as for the other commands; --kind cs or me writes (and instantiates) that interface alone."""
    from pathlib import Path

    from mfm_sym.cli import main

    examples = Path(__file__).resolve().parents[1] / "examples"
    out = tmp_path / "rods.fmu"
    assert main(["export", "fmu", str(examples / "double_pendulum.toml"), "--out", str(out), "--kind", "cs",
                 "--fmi", "3", "--no-directional-derivatives", "-q"]) == 0
    assert validate_fmu(str(out)) == []
    md = read_model_description(str(out))
    assert md.coSimulation is not None and md.modelExchange is None
    v = {x.name: x for x in md.modelVariables}
    assert float(v["L1"].start) == 1.0 and float(v["theta1"].start) == 1.0  # the file's parameters and [initial]
    assert (v["L1"].unit, v["g"].unit, v["theta1.rate"].unit, v["solver.internal_step"].unit) == ("m", "m/s^2",
                                                                                                  "rad/s", "s")
    res = simulate_fmu(str(out), stop_time=1.0, output=["energy.total"])
    E = res["energy.total"]
    assert abs(E[-1] - E[0]) < 1e-7 * abs(E[0])  # no friction: the energy is kept (to RK4 at 0.01 s)
    urdf = tmp_path / "two_links.urdf"
    urdf.write_text(TWO_LINKS_URDF)
    out = tmp_path / "two_links.fmu"
    assert main(["export", "fmu", str(urdf), "--out", str(out), "--kind", "me", "--no-directional-derivatives",
                 "-q"]) == 0
    assert validate_fmu(str(out)) == []
    md = read_model_description(str(out))
    assert md.modelExchange is not None and md.coSimulation is None
    assert float({x.name: x for x in md.modelVariables}["g"].start) == 9.81
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(out)), modelIdentifier=md.modelExchange.modelIdentifier,
                      instanceName="cs")
    with pytest.raises(Exception, match="[Ff]ailed to instantiate"):
        slave.instantiate()
    assert "this FMU was exported without Co-Simulation" in capfd.readouterr().out


def test_no_compiler_is_one_clear_error(tmp_path, monkeypatch):
    monkeypatch.setenv("CC", "no-such-compiler-here")
    with pytest.raises(ExportError, match="cannot build the FMU mfm_two_link_arm.*no-such-compiler-here"):
        export_fmu(derive(models.two_link_arm()), tmp_path / "a.fmu", directional_derivatives=False)
    monkeypatch.setenv("CC", "false")  # a compiler that fails
    with pytest.raises(ExportError, match="could not build the FMU mfm_two_link_arm"):
        export_fmu(derive(models.two_link_arm()), tmp_path / "a.fmu", directional_derivatives=False)
    assert not list(tmp_path.iterdir())


def test_fmu_state_get_set_and_serialize_replay_a_step(arm):
    """canGetAndSetFMUstate and canSerializeFMUstate: a saved state replays the same steps."""
    from fmpy import extract, instantiate_fmu

    _, path = arm
    md = read_model_description(path)
    fmu = instantiate_fmu(extract(path), md, fmi_type="CoSimulation")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr["theta1"], vr["tau1"]], [1.0, 0.3])
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 0.25)
    state = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(state)
    fmu.doStep(0.25, 0.25)
    first = fmu.getReal([vr["theta1.angle"], vr["theta2.rate"]])
    fmu.setFMUstate(state)
    fmu.doStep(0.25, 0.25)
    assert fmu.getReal([vr["theta1.angle"], vr["theta2.rate"]]) == first
    restored = fmu.deSerializeFMUstate(blob)
    fmu.setFMUstate(restored)
    fmu.doStep(0.25, 0.25)
    assert fmu.getReal([vr["theta1.angle"], vr["theta2.rate"]]) == first
    fmu.freeFMUstate(state)
    fmu.freeFMUstate(restored)
    fmu.terminate()
    fmu.freeInstance()


def test_two_instances_step_independently_and_fixed_parameters_stay_fixed(top):
    """Two instances of one FMU in one process (canBeInstantiatedOnlyOncePerProcess=false) keep their own
    states; after initialization a fixed parameter is refused, a tunable one (g: only the forcing reads it)
    is taken."""
    from fmpy import extract, instantiate_fmu
    from fmpy.fmi1 import FMICallException

    _, path = top
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    folder = extract(path)

    def start(roll):
        fmu = instantiate_fmu(folder, md, fmi_type="CoSimulation")
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.setReal([vr["R1_22"], vr["R1_23"], vr["R1_32"], vr["R1_33"]],
                    [np.cos(roll), -np.sin(roll), np.sin(roll), np.cos(roll)])
        fmu.exitInitializationMode()
        return fmu

    def run(fmus, n=20):
        out = [[] for _ in fmus]
        for k in range(n):
            for f, o in zip(fmus, out):
                f.doStep(0.05 * k, 0.05)
                o.append(f.getReal([vr["top.roll"], vr["omega1_1"]]))
        return [np.array(o) for o in out]

    a, b = start(0.3), start(-0.1)
    together = run([a, b])
    alone = [run([start(0.3)])[0], run([start(-0.1)])[0]]
    assert np.array_equal(together[0], alone[0]) and np.array_equal(together[1], alone[1])
    assert not np.allclose(together[0], together[1])
    with pytest.raises(FMICallException):
        a.setReal([vr["m"]], [2.0])
    a.setReal([vr["g"]], [1.62])  # the top on the Moon, from now on
    assert a.getReal([vr["g"]]) == [1.62]
