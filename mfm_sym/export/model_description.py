"""``modelDescription.xml`` (FMI 2.0 and 3.0) and ``buildDescription.xml`` (FMI 3.0) of an FMU.

Every variable is a Real (FMI 2) or Float64 (FMI 3) with the value reference of
:mod:`mfm_sym.export.variables`. ModelStructure lists the outputs, the state derivatives and
the initial unknowns (the outputs and derivatives, which are calculated from the states and
parameters); dependencies are not listed, which the standard reads as "may depend on every
known".
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

from .. import __version__
from .variables import FmuInterface

__all__ = ["fmi2_model_description", "fmi3_model_description", "build_description_xml"]

_TOOL = f"mfm_sym {__version__}"


def _text(root: ET.Element) -> str:
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _num(x: float) -> str:
    return repr(float(x))


def _attrs(**kw) -> dict[str, str]:
    return {k: v for k, v in kw.items() if v is not None}


def _unit_definitions(root: ET.Element, itf: FmuInterface) -> None:
    """One Unit per unit name used (a name only: model files give units as free text)."""
    units = sorted({v.unit for v in itf.variables if v.unit})
    if units:
        ud = ET.SubElement(root, "UnitDefinitions")
        for u in units:
            ET.SubElement(ud, "Unit", name=u)


def fmi2_model_description(itf: FmuInterface, identifier: str, token: str, kind: str, stop_time: float = 10.0,
                           directional_derivatives: bool = False) -> str:
    """The FMI 2.0 modelDescription.xml."""
    root = ET.Element("fmiModelDescription", _attrs(
        fmiVersion="2.0", modelName=itf.name, guid=token, description=itf.description or None,
        generationTool=_TOOL, variableNamingConvention="structured", numberOfEventIndicators="0"))
    common = dict(modelIdentifier=identifier, canGetAndSetFMUstate="true", canSerializeFMUstate="true",
                  providesDirectionalDerivative="true" if directional_derivatives else "false",
                  canNotUseMemoryManagementFunctions="true")
    if kind in ("me", "both"):
        me = ET.SubElement(root, "ModelExchange", common)
        files = ET.SubElement(me, "SourceFiles")
        ET.SubElement(files, "File", name="fmi2.c")
    if kind in ("cs", "both"):
        cs = ET.SubElement(root, "CoSimulation", {**common, "canHandleVariableCommunicationStepSize": "true"})
        files = ET.SubElement(cs, "SourceFiles")
        ET.SubElement(files, "File", name="fmi2.c")
    _unit_definitions(root, itf)
    ET.SubElement(root, "DefaultExperiment", startTime="0", stopTime=_num(stop_time), stepSize=_num(itf.step))
    mv = ET.SubElement(root, "ModelVariables")
    index: dict[int, int] = {}
    # the time is implicit in FMI 2.0 (an explicit independent variable has no start value, which the FMI
    # Library under libcosim reports as an error)
    for k, v in enumerate((v for v in itf.variables if v.causality != "independent"), start=1):
        index[v.vr] = k
        sv = ET.SubElement(mv, "ScalarVariable", _attrs(
            name=v.name, valueReference=str(v.vr), description=v.description or None, causality=v.causality,
            variability=v.variability, initial=v.initial))
        ET.SubElement(sv, "Real", _attrs(unit=v.unit, start=None if v.start is None else _num(v.start),
                                         derivative=None if v.derivative_of is None else str(index[v.derivative_of])))
    ms = ET.SubElement(root, "ModelStructure")
    outputs = [v for v in itf.variables if v.causality == "output"]
    derivatives = [v for v in itf.variables if v.derivative_of is not None]
    if outputs:  # FMI 2.0
        el = ET.SubElement(ms, "Outputs")
        for v in outputs:
            ET.SubElement(el, "Unknown", index=str(index[v.vr]))
    el = ET.SubElement(ms, "Derivatives")
    for v in derivatives:
        ET.SubElement(el, "Unknown", index=str(index[v.vr]))
    el = ET.SubElement(ms, "InitialUnknowns")
    for v in sorted(outputs + derivatives, key=lambda v: index[v.vr]):
        ET.SubElement(el, "Unknown", index=str(index[v.vr]))
    return _text(root)


def fmi3_model_description(itf: FmuInterface, identifier: str, token: str, kind: str, stop_time: float = 10.0,
                           directional_derivatives: bool = False) -> str:
    """The FMI 3.0 modelDescription.xml."""
    root = ET.Element("fmiModelDescription", _attrs(
        fmiVersion="3.0", modelName=itf.name, instantiationToken=token, description=itf.description or None,
        generationTool=_TOOL, variableNamingConvention="structured"))
    common = dict(modelIdentifier=identifier, canGetAndSetFMUState="true", canSerializeFMUState="true",
                  providesDirectionalDerivatives="true" if directional_derivatives else "false")
    if kind in ("me", "both"):
        ET.SubElement(root, "ModelExchange", {**common, "needsCompletedIntegratorStep": "true"})
    if kind in ("cs", "both"):
        ET.SubElement(root, "CoSimulation", {**common, "canHandleVariableCommunicationStepSize": "true"})
    _unit_definitions(root, itf)
    ET.SubElement(root, "DefaultExperiment", startTime="0", stopTime=_num(stop_time), stepSize=_num(itf.step))
    mv = ET.SubElement(root, "ModelVariables")
    for v in itf.variables:
        ET.SubElement(mv, "Float64", _attrs(
            name=v.name, valueReference=str(v.vr), description=v.description or None, causality=v.causality,
            variability=v.variability, initial=v.initial, unit=v.unit, start=None if v.start is None else _num(v.start),
            derivative=None if v.derivative_of is None else str(v.derivative_of)))
    ms = ET.SubElement(root, "ModelStructure")
    outputs = [v for v in itf.variables if v.causality == "output"]
    derivatives = [v for v in itf.variables if v.derivative_of is not None]
    for v in outputs:
        ET.SubElement(ms, "Output", valueReference=str(v.vr))
    for v in derivatives:
        ET.SubElement(ms, "ContinuousStateDerivative", valueReference=str(v.vr))
    for v in sorted(outputs + derivatives, key=lambda v: v.vr):
        ET.SubElement(ms, "InitialUnknown", valueReference=str(v.vr))
    return _text(root)


def build_description_xml(identifier: str, main: str) -> str:
    """FMI 3.0 ``sources/buildDescription.xml``: one C99 file (it includes the others) and libm."""
    root = ET.Element("fmiBuildDescription", fmiVersion="3.0")
    bc = ET.SubElement(root, "BuildConfiguration", modelIdentifier=identifier)
    sfs = ET.SubElement(bc, "SourceFileSet", language="C99")
    ET.SubElement(sfs, "SourceFile", name=main)
    ET.SubElement(bc, "Library", name="m")
    return _text(root)
