"""Importers: models from other formats (URDF). Nothing downstream knows where a model came from."""

from .urdf import URDFError, model_from_urdf

__all__ = ["URDFError", "model_from_urdf"]
