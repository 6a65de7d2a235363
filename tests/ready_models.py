"""The ready models the reference tests compare, by the names of ``reference.kane_models``."""

from functools import lru_cache

from mfm_sym import derive, models

MODELS = {
    "planar_pendulum": models.planar_pendulum,
    "double_pendulum": models.double_pendulum,
    "two_link_arm": models.two_link_arm,
    "rigid_body": models.rigid_body,
    "heavy_top": models.heavy_top,
    "ship_crane": models.ship_crane,
    "ship_crane_offset": lambda: models.ship_crane(boom_cm_offset=True),
    "simplified_ship_crane": models.simplified_ship_crane,
    "chain3": lambda: models.chain(3),
}


@lru_cache(maxsize=None)
def derived(name: str):
    """The derived model of ``MODELS[name]``, built once per test session."""
    return derive(MODELS[name]())
