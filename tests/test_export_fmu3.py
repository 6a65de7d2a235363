"""FMI 3.0 FMUs (Model Exchange and Co-Simulation), validated and run by fmpy, against simulate()."""

from __future__ import annotations

import zipfile

import numpy as np
import pytest

pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from mfm_sym import derive, models  # noqa: E402
from mfm_sym.export import export_fmu  # noqa: E402
from mfm_sym.simulation import simulate  # noqa: E402

SHIP_STEP = 0.05


@pytest.fixture(scope="module")
def ship3(tmp_path_factory):
    dm = derive(models.ship_crane_at_sea())
    return dm, str(export_fmu(dm, tmp_path_factory.mktemp("fmu3") / "ship.fmu", fmi_version=3, step=SHIP_STEP,
                              directional_derivatives=False))


@pytest.fixture(scope="module")
def arm3(tmp_path_factory):
    dm = derive(models.two_link_arm())
    return dm, str(export_fmu(dm, tmp_path_factory.mktemp("fmu3") / "arm.fmu", fmi_version=3, step=0.01))


def test_fmi3_fmus_validate_with_fmpy(ship3, arm3):
    for _, path in (ship3, arm3):
        assert validate_fmu(path) == []
        md = read_model_description(path, validate=True)
        assert md.fmiVersion == "3.0"
        assert md.modelExchange is not None and md.coSimulation is not None
        with zipfile.ZipFile(path) as z:
            names = set(z.namelist())
        assert {"sources/buildDescription.xml", "sources/fmi3.c", "sources/model.c",
                "binaries/x86_64-linux/" + md.coSimulation.modelIdentifier + ".so"} <= names
    md = read_model_description(arm3[1])
    v = {x.name: x for x in md.modelVariables}
    assert v["tau1"].causality == "input" and v["time"].causality == "independent"
    assert [d.variable.derivative.name for d in md.derivatives] == ["theta1", "theta2", "theta1_dot", "theta2_dot"]


def _ship_reference(dm, dt, t):
    res = simulate(dm, 60.0, dt, "lie-rk4", models.default_parameters("ship_crane_at_sea"), backend="c")
    k = np.searchsorted(res.t, np.asarray(t) - 1e-9)
    rpy = res.roll_pitch_yaw(1)[k]
    return {"ship.roll": rpy[:, 0], "ship.pitch": rpy[:, 1], "ship.x3": res["x1_3"][k],
            "omega1_1": res["omega1_1"][k]}


def test_fmi3_ship_at_sea_co_simulation_and_model_exchange_over_60_s(ship3):
    dm, path = ship3
    out = ["ship.roll", "ship.pitch", "ship.x3", "omega1_1"]
    cs = simulate_fmu(path, stop_time=60.0, output_interval=0.5, output=out)
    ref = _ship_reference(dm, SHIP_STEP, cs["time"])
    for name in out:
        assert np.abs(cs[name] - ref[name]).max() <= 1e-9, name
    me = simulate_fmu(path, fmi_type="ModelExchange", relative_tolerance=1e-12, stop_time=60.0, output_interval=0.5,
                      output=out)
    ref = _ship_reference(dm, 0.005, me["time"])
    for name in out:
        assert np.abs(me[name] - ref[name]).max() <= 1e-6, name


def test_fmi3_arm_with_constant_torques_equals_simulate(arm3):
    dm, path = arm3
    p = {**models.default_parameters("two_link_arm"), "tau1": 0.4, "tau2": -0.1}
    cs = simulate_fmu(path, stop_time=2.0, output_interval=0.1, output=["theta1.angle", "theta2.rate"],
                      start_values={"theta1": 1.0, "tau1": 0.4, "tau2": -0.1})
    ref = simulate(dm, 2.0, 0.01, "lie-rk4", p, {"theta1": 1.0}, backend="c")
    k = np.searchsorted(ref.t, cs["time"] - 1e-9)
    assert np.abs(cs["theta1.angle"] - ref["theta1"][k]).max() <= 1e-10
    assert np.abs(cs["theta2.rate"] - ref["theta2_dot"][k]).max() <= 1e-10


def test_fmi3_directional_derivatives_equal_linearize(arm3):
    from fmpy import extract, instantiate_fmu

    dm, path = arm3
    md = read_model_description(path)
    with zipfile.ZipFile(path) as z:
        text = z.read("modelDescription.xml").decode()
    assert text.count('providesDirectionalDerivatives="true"') == 2  # ModelExchange and CoSimulation
    fmu = instantiate_fmu(extract(path), md, fmi_type="ModelExchange")
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.enterContinuousTimeMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    x0 = [0.4, -0.2, 0.3, 0.1]
    states = [vr[n] for n in ("theta1", "theta2", "theta1_dot", "theta2_dot")]
    import ctypes

    fmu.setContinuousStates((ctypes.c_double * 4)(*x0), 4)
    fmu.setFloat64([vr["tau1"], vr["tau2"]], [0.5, -0.25])
    ders = [d.variable.valueReference for d in md.derivatives]
    A, B = dm.linearize(x0[:2], x0[2:], models.default_parameters("two_link_arm"), inputs=[0.5, -0.25])
    for k in range(4):
        col = np.array(fmu.getDirectionalDerivative(ders, states, list(np.eye(4)[k])))
        assert np.allclose(col, A[:, k], rtol=1e-10, atol=1e-12)
    col = np.array(fmu.getDirectionalDerivative(ders, [vr["tau2"]], [1.0]))
    assert np.allclose(col, B[:, 1], rtol=1e-10, atol=1e-12)
    fmu.terminate()
    fmu.freeInstance()


def test_fmi3_model_exchange_projects_R_onto_SO3_at_step_events(tmp_path):
    path = str(export_fmu(derive(models.heavy_top()), tmp_path / "top.fmu", fmi_version=3,
                          initial={"roll1": 0.3, "omega1_3": 30.0}, directional_derivatives=False))
    names = [f"R1_{i}{j}" for i in (1, 2, 3) for j in (1, 2, 3)]
    me = simulate_fmu(path, fmi_type="ModelExchange", relative_tolerance=1e-5, stop_time=5.0, output_interval=0.01,
                      output=names, record_events=True)
    R = np.stack([me[n] for n in names], axis=-1).reshape(-1, 3, 3)
    err = np.abs(np.einsum("nki,nkj->nij", R, R) - np.eye(3)).max(axis=(1, 2))
    assert err[1::2].max() > 1e-8 and err[2::2].max() <= 1e-14  # before and after each step event
