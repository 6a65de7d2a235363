"""The variables of an exported model: what the FMU's value references mean, in one table.

Value references follow the layout of the FMU's C (``templates/common.h``): 0 the time,
1 … NP the parameter vector p of the generated C (the inputs are entries of p too), then the
states y = [q, u] (engine order, :mod:`mfm_sym.simulation.layout`), their derivatives, the
outputs, and last the internal step of Co-Simulation.

Outputs, for a user who connects the FMU to others: each joint's angle (revolute) or
displacement (prismatic) and its rate, free or prescribed; the position x^(α) and roll, pitch
and yaw (Z-Y-X, :mod:`mfm_sym.simulation.angles`) of every free or spherical body (relative to
its parent, if it has one); the kinetic, potential and total energy.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Mapping, Sequence

import numpy as np

from ..codegen.system import CodegenError, System
from ..model import Free, Prismatic, Revolute, Spherical

__all__ = ["ExportError", "Variable", "Output", "FmuInterface", "interface_of"]


class ExportError(ValueError):
    """The model or the options cannot be exported; the message names what and where."""


@dataclass(frozen=True)
class Variable:
    """One FMI variable (Float64 / Real)."""

    name: str
    vr: int
    causality: str  #: independent, parameter, input, output, local
    variability: str  #: fixed, tunable, continuous
    description: str = ""
    start: float | None = None
    initial: str | None = None  #: exact, calculated (None: the standard's default)
    derivative_of: int | None = None  #: vr of the state this is the derivative of
    unit: str | None = None


@dataclass(frozen=True)
class Output:
    """One output: its name, its description and the C expression that computes it."""

    name: str
    description: str
    c_value: str
    unit: str | None = None


@dataclass
class FmuInterface:
    """Everything an FMU of a derived model declares, in value-reference order."""

    name: str
    description: str
    system: System
    parameter_names: list[str]
    parameter_start: list[float]
    parameter_kind: list[str]  #: fixed, tunable, input
    inputs: list[str]
    state_names: list[str]
    state_start: list[float]
    outputs: list[Output]
    step: float
    units: dict[str, str] = field(default_factory=dict)  #: unit of a parameter by name (a model file's)
    variables: list[Variable] = field(default_factory=list)
    power_bonds: list[tuple[str, str, str]] = field(default_factory=list)  #: (name, effort, flow)

    def variable(self, name: str) -> Variable:
        for v in self.variables:
            if v.name == name:
                return v
        raise KeyError(name)


def _parameter_kinds(system: System, inputs: Sequence[str]) -> dict[str, str]:
    """fixed (inertia, geometry, prescribed motions: a change mid-run would not be a model of anything
    physical), tunable (a parameter only the forcing reads: loads, gravity) or input."""
    structural: set[str] = set()
    for group in ("mass", "qdot", "prescribed"):
        structural |= {sym.name for _, _, sym in system.block(group).inputs}
    prescribed = {sym.name for _, _, sym in system.block("prescribed").inputs}
    out = {}
    for e in system.parameters:
        n = e.symbol.name
        if n in inputs:
            if n in prescribed:
                raise ExportError(f"model {system.name!r}: {n} cannot be an input: the prescribed motion uses it, "
                                  "and its closed form holds only for a constant value")
            out[n] = "input"
        else:
            out[n] = "fixed" if n in structural else "tunable"
    return out


def interface_of(derived, parameters: Mapping[str, float] | None = None, inputs: Sequence[str] | None = None,
                 initial: Mapping[str, object] | None = None, step: float = 0.01,
                 units: Mapping[str, str] | None = None) -> FmuInterface:
    """The variables of the FMU of ``derived``: parameters with start values (``parameters`` over the
    model's defaults) and ``units`` (by name, e.g. a model file's), the ``inputs`` (default: the model's
    inputs, i.e. its actuators unless it names others), states, derivatives, outputs."""
    from ..numeric.interface import NumericBackend
    from ..simulation.layout import initial_state

    model = derived.model
    try:
        system = System(derived)
    except CodegenError as exc:
        raise ExportError(f"nothing to export: {exc}") from None
    names = [e.symbol.name for e in system.parameters]
    defaults = dict(default_parameter_values(derived))
    given = dict(parameters or {})
    unknown = sorted(set(given) - set(names))
    if unknown:
        raise ExportError(f"model {model.name!r}: unknown parameter(s) {', '.join(unknown)} "
                          f"(parameters: {', '.join(names) or 'none'})")
    values = {**defaults, **given}
    if inputs is None:  # the model's inputs (Model.inputs where the model names them), else its actuators
        declared = getattr(model, "inputs", None)
        inputs = [s.name for s in declared] if declared is not None else [a.symbol.name for a in model.actuators]
    inputs = list(inputs)
    bad = [n for n in inputs if n not in names]
    if bad:
        raise ExportError(f"model {model.name!r}: input(s) {', '.join(bad)} are not parameters of the model "
                          f"(parameters: {', '.join(names) or 'none'})")
    if len(set(inputs)) != len(inputs):
        raise ExportError(f"model {model.name!r}: an input is named twice in {inputs}")
    for n in inputs:
        values.setdefault(n, 0.0)
    missing = [n for n in names if n not in values]
    if missing:
        raise ExportError(f"model {model.name!r}: no value for parameter(s) {', '.join(missing)}; give them "
                          "(--param NAME=VALUE, or parameters={...})")
    for n in names:
        v = values[n]
        if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)) or not np.isfinite(v):
            raise ExportError(f"model {model.name!r}: parameter {n} = {v!r} is not a finite number")
    units = {k: str(v) for k, v in (units or {}).items() if v}
    odd = sorted(set(units) - set(names))
    if odd:
        raise ExportError(f"model {model.name!r}: units given for unknown parameter(s) {', '.join(odd)}")
    if not (isinstance(step, (int, float)) and np.isfinite(step) and step > 0):
        raise ExportError(f"the internal step must be a positive number, got {step!r}")
    kinds = _parameter_kinds(system, inputs)

    # what initial_state reads of a numeric backend: the model, the state's names, R = I and zero angles
    lay = SimpleNamespace(model=model, coordinates=[e.symbol.name for e in system.coordinates],
                          speeds=[e.symbol.name for e in system.speeds])
    lay.initial_configuration = lambda: NumericBackend.initial_configuration(lay)
    q0, u0 = initial_state(lay, initial)
    outputs = _outputs(system)
    itf = FmuInterface(model.name, model.description, system, names, [float(values[n]) for n in names],
                       [kinds[n] for n in names], inputs, lay.coordinates + lay.speeds,
                       [float(v) for v in np.concatenate([q0, u0])], outputs, float(step), units)
    itf.variables = _variables(itf)
    itf.power_bonds = _power_bonds(itf)
    return itf


def default_parameter_values(derived) -> dict[str, float]:
    """The model's own default values (:attr:`DerivedModel.default_parameters`), over those of a
    ready model of the same name (:func:`mfm_sym.models.default_parameters`)."""
    from .. import models
    from ..model import ModelError

    out: dict[str, float] = {}
    name = derived.model.name
    if name in models.READY_MODELS or (name.startswith("chain") and name[5:].isdigit()):
        try:
            out.update(models.default_parameters(name))
        except ModelError:
            pass
    out.update(getattr(derived, "default_parameters", None) or {})
    return {k: v for k, v in out.items() if k in set(derived.parameters)}


def _outputs(system: System) -> list[Output]:
    model = system.model
    free_q = [e.symbol for e in system.coordinates]
    free_u = [e.symbol for e in system.speeds]
    pres = [c.coordinate for c in system.prescribed]
    out: list[Output] = []
    nq = system.nq
    for b in model.bodies:
        j = b.joint
        if isinstance(j, (Revolute, Prismatic)):
            q = b.coordinates[0]
            what = "angle" if isinstance(j, Revolute) else "displacement"
            unit = "rad" if isinstance(j, Revolute) else "m"
            if q in pres:
                k = pres.index(q)
                value, rate, how = f"pres[{3 * k}]", f"pres[{3 * k + 1}]", "prescribed"
            else:
                value, rate, how = f"y[{free_q.index(q)}]", f"y[{nq + free_u.index(model.speed_of(q))}]", "free"
            out.append(Output(f"{q.name}.{what}", f"joint of {b.name}: {what} {q.name} ({how})", value, unit))
            out.append(Output(f"{q.name}.rate", f"joint of {b.name}: rate of {q.name} ({how})", rate, f"{unit}/s"))
        if isinstance(j, Free):
            for i, s in enumerate(b.x):
                out.append(Output(f"{b.name}.x{i + 1}", f"position of the centre of mass of {b.name}, inertial "
                                  f"component {i + 1}", f"y[{free_q.index(s)}]", "m"))
        if isinstance(j, (Free, Spherical)) and model.dim == 3:
            r = [rb.body for rb in system.rotations].index(b.name)
            rel = f" relative to {b.parent}" if b.parent else ""
            for k, a in enumerate(("roll", "pitch", "yaw")):
                out.append(Output(f"{b.name}.{a}", f"{a} of {b.name}{rel} (R = R3(yaw) R2(pitch) R1(roll))",
                                  f"rpy[{3 * r + k}]", "rad"))
        elif isinstance(j, (Free, Spherical)):
            s = b.coordinates[-1]
            out.append(Output(f"{b.name}.angle", f"rotation angle of {b.name}", f"y[{free_q.index(s)}]", "rad"))
    out.append(Output("energy.kinetic", "kinetic energy K (Eq. 38)", "e[0]"))
    out.append(Output("energy.potential", "potential energy U of gravity and springs", "e[1]"))
    out.append(Output("energy.total", "total energy K + U", "e[0] + e[1]"))
    return out


def _variables(itf: FmuInterface) -> list[Variable]:
    s = itf.system
    vs = [Variable("time", 0, "independent", "continuous", "time", unit="s")]
    roles = {e.symbol.name: e.description for e in s.parameters}
    for i, (n, v, kind) in enumerate(zip(itf.parameter_names, itf.parameter_start, itf.parameter_kind)):
        unit = itf.units.get(n)
        if kind == "input":
            vs.append(Variable(n, 1 + i, "input", "continuous", roles[n], v, unit=unit))
        else:
            vs.append(Variable(n, 1 + i, "parameter", kind, roles[n], v, "exact", unit=unit))
    base = 1 + len(itf.parameter_names)
    desc = [e.description for e in s.coordinates + s.speeds]
    ny = len(itf.state_names)
    for k, (n, v) in enumerate(zip(itf.state_names, itf.state_start)):
        vs.append(Variable(n, base + k, "local", "continuous", desc[k], v, "exact"))
    for k, n in enumerate(itf.state_names):
        vs.append(Variable(f"der({n})", base + ny + k, "local", "continuous", f"time derivative of {n}",
                           None, None, base + k))
    o = base + 2 * ny
    for k, out in enumerate(itf.outputs):
        vs.append(Variable(out.name, o + k, "output", "continuous", out.description, unit=out.unit))
    vs.append(Variable("solver.internal_step", o + len(itf.outputs), "parameter", "fixed",
                       "Co-Simulation: the step of the Lie-group RK4 inside fmi2DoStep / fmi3DoStep",
                       itf.step, "exact", unit="s"))
    return vs


def _power_bonds(itf: FmuInterface) -> list[tuple[str, str, str]]:
    """(joint, torque or force input, rate output) of each actuator that is an input."""
    model = itf.system.model
    outs = {o.name for o in itf.outputs}
    bonds = []
    for a in model.actuators:
        if a.symbol.name not in itf.inputs:
            continue
        b = model.body(a.body)
        q = b.coordinates[0]
        if f"{q.name}.rate" in outs:
            bonds.append((q.name, a.symbol.name, f"{q.name}.rate"))
    return bonds
