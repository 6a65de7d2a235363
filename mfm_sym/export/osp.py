"""``OspModelDescription.xml`` (OSP Interface Specification 1.0) of an exported FMU.

Each motor of the model that is an input of the FMU becomes a power bond: an
``AngularMechanicalPort`` (a revolute joint: the torque input with the joint's rate output) or a
``LinearMechanicalPort`` (a prismatic joint: the force with the joint's velocity), so an OSP user
can connect a motor or winch model to it with one VariableGroupConnection. The other inputs are
listed as a ``Generic`` group. The file travels in the FMU's ``extra/`` folder; OSP reads it as
``<FMU name>_OspModelDescription.xml`` beside the FMU (:func:`write_osp_model_description`).
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path

from ..model import Revolute
from .variables import FmuInterface

__all__ = ["OSP_NAMESPACE", "osp_model_description", "write_osp_model_description"]

OSP_NAMESPACE = "https://open-simulation-platform.com/OspModelDescription/1.0.0"


def osp_model_description(itf: FmuInterface) -> str:
    """The XML text: one mechanical port per motor input, the other inputs as a Generic group."""
    root = ET.Element("OspModelDescription", xmlns=OSP_NAMESPACE, version="1.0")
    groups = ET.SubElement(root, "VariableGroups")
    model = itf.system.model
    bonded = set()
    for joint, effort, flow in itf.power_bonds:
        body = next(b for b in model.bodies if b.coordinates and b.coordinates[0].name == joint)
        angular = isinstance(body.joint, Revolute)
        port = ET.SubElement(groups, "AngularMechanicalPort" if angular else "LinearMechanicalPort",
                             name=f"{joint}.motor")
        e = ET.SubElement(port, "Torque" if angular else "Force", name=f"{joint}.motor.{'torque' if angular else 'force'}")
        ET.SubElement(e, "Variable", ref=effort)
        f = ET.SubElement(port, "AngularVelocity" if angular else "LinearVelocity", name=f"{joint}.motor.rate")
        ET.SubElement(f, "Variable", ref=flow)
        bonded.add(effort)
    rest = [n for n in itf.inputs if n not in bonded]
    if rest:
        g = ET.SubElement(groups, "Generic", name="inputs")
        for n in rest:
            ET.SubElement(g, "Variable", ref=n)
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def write_osp_model_description(fmu: str | os.PathLike) -> Path:
    """Copy the OspModelDescription.xml of an exported FMU next to it, where OSP looks for it
    (``<name>_OspModelDescription.xml``); returns its path."""
    import zipfile

    fmu = Path(fmu)
    target = fmu.with_name(fmu.stem + "_OspModelDescription.xml")
    with zipfile.ZipFile(fmu) as z:
        target.write_bytes(z.read("extra/OspModelDescription.xml"))
    return target
