"""Exports of a derived model for other tools: Functional Mock-up Units (FMI 2.0 and 3.0).

* :func:`export_fmu` — an FMU with Model Exchange and/or Co-Simulation, generated C inside
  (:mod:`mfm_sym.export.fmu`);
* :func:`interface_of` — the variables such an FMU declares (:mod:`mfm_sym.export.variables`);
* :mod:`mfm_sym.export.jacobians` — its exact directional derivatives;
* :func:`write_osp_model_description` — the Open Simulation Platform's description of its
  power bonds (:mod:`mfm_sym.export.osp`).
"""

from .fmu import FMI_VERSIONS, KINDS, export_fmu, platform_folder
from .osp import osp_model_description, write_osp_model_description
from .variables import ExportError, FmuInterface, Variable, interface_of

__all__ = ["export_fmu", "ExportError", "interface_of", "FmuInterface", "Variable", "KINDS", "FMI_VERSIONS",
           "platform_folder", "osp_model_description", "write_osp_model_description"]
