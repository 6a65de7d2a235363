"""The MFM equations of every ready model against an independent Kane derivation.

For each model, at 20 random states and random physically valid parameter sets (loads
included and random), ``dm.mass_matrix`` must equal Kane's M_k and ``dm.forcing`` Kane's f_k
row by row (the speeds are the same quantities in the same order, so the rows coincide),
to a row-wise relative error of 1e-9. Energies and momenta are compared the same way, since
the conservation tests rely on them.
"""

from __future__ import annotations

import sys
import zlib
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from reference import LOAD_NAMES, random_parameters, random_state, row_relative_error  # noqa: E402
from reference.kane_models import reference  # noqa: E402


TOLERANCE = 1e-9
N_STATES = 20

from ready_models import MODELS, derived  # noqa: E402


def seed_of(name: str) -> int:
    """A seed fixed per model (``hash`` of a str changes from run to run)."""
    return zlib.crc32(name.encode())


def draws(name: str, seed: int, loads: bool = True):
    """N_STATES random (t, q, u, p) for model ``name``."""
    dm = derived(name)
    rng = np.random.default_rng(seed)
    for _ in range(N_STATES):
        p = random_parameters(dm.parameters, dm.model.dim, rng, loads=loads)
        q, u = random_state(dm.coordinates, dm.speeds, rng)
        yield float(rng.uniform(0.0, 10.0)), q, u, p


@pytest.mark.parametrize("name", list(MODELS))
def test_same_variables(name):
    """The reference reads exactly our configuration and speeds (by name, in order) and parameters (by name)."""
    dm, ref = derived(name), reference(name)
    assert dm.speeds == ref.speeds
    assert dm.coordinates == ref.coordinates
    assert sorted(dm.parameters) == sorted(ref.parameters)


@pytest.mark.parametrize("name", list(MODELS))
def test_equations_of_motion_match_kane(name):
    dm, ref = derived(name), reference(name)
    worst_M = worst_f = 0.0
    for i, (t, q, u, p) in enumerate(draws(name, seed=seed_of(name))):
        M_k, f_k = ref.equations(t, q, u, p)
        M, f = dm.mass_matrix(t, q, p), dm.forcing(t, q, u, p)
        assert M.shape == M_k.shape and f.shape == f_k.shape
        err_M, err_f = row_relative_error(M, M_k), row_relative_error(f, f_k)
        assert err_M <= TOLERANCE, f"{name}, draw {i}: M* differs from Kane's by {err_M:.2e}\n{M}\n{M_k}"
        assert err_f <= TOLERANCE, f"{name}, draw {i}: forcing differs from Kane's by {err_f:.2e}\n{f}\n{f_k}"
        worst_M, worst_f = max(worst_M, err_M), max(worst_f, err_f)
    print(f"{name}: worst row-relative error M {worst_M:.1e}, forcing {worst_f:.1e}")


@pytest.mark.parametrize("name", list(MODELS))
def test_energy_matches_kane(name):
    dm, ref = derived(name), reference(name)
    for i, (t, q, u, p) in enumerate(draws(name, seed=seed_of(name) + 1)):
        err = row_relative_error(dm.energy(t, q, u, p), ref.energy(t, q, u, p))
        assert err <= TOLERANCE, f"{name}, draw {i}: (K, U) differ from the reference by {err:.2e}"


@pytest.mark.parametrize("name", [n for n in MODELS if MODELS[n]().dim == 3])
def test_momenta_match_kane(name):
    dm, ref = derived(name), reference(name)
    for i, (t, q, u, p) in enumerate(draws(name, seed=seed_of(name) + 2)):
        L, H = dm.momenta(t, q, u, p)
        L_k, H_k = ref.momenta(t, q, u, p)
        # each vector against its own scale (linear and angular momenta have different units)
        assert row_relative_error(L[None, :], L_k[None, :]) <= TOLERANCE, f"{name}, draw {i}: L {L} vs {L_k}"
        assert row_relative_error(H[None, :], H_k[None, :]) <= TOLERANCE, f"{name}, draw {i}: H_O {H} vs {H_k}"


@pytest.mark.parametrize("name", ["ship_crane_offset", "two_link_arm"])
def test_every_load_reaches_the_equations_with_its_sign(name):
    """Flipping the sign of any one load on the MFM side must break the agreement: the loads are
    exercised by the comparison, and with the reference's sign conventions."""
    dm, ref = derived(name), reference(name)
    t, q, u, p = next(draws(name, seed=7))
    load_names = [n for n in dm.parameters if LOAD_NAMES.match(n)]
    assert load_names, f"{name} has no loads"
    _, f_k = ref.equations(t, q, u, p)
    assert row_relative_error(dm.forcing(t, q, u, p), f_k) <= TOLERANCE
    for n in load_names:
        flipped = dict(p, **{n: -p[n]})
        err = row_relative_error(dm.forcing(t, q, u, flipped), f_k)
        assert err > 1e-3, f"{name}: the load {n!r} does not show in the comparison (error {err:.1e})"


def test_reference_refuses_gimbal_lock_and_non_rotations():
    ref = reference("rigid_body")
    p = {"m": 1.0, "J1": 1.0, "J2": 1.5, "J3": 2.0}
    c, s = np.cos(np.pi / 2), np.sin(np.pi / 2)
    R_lock = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])  # R₂(π/2): a2 = 90°
    with pytest.raises(ValueError, match="gimbal"):
        ref.equations(0.0, [0, 0, 0, *R_lock.ravel()], np.zeros(6), p)
    with pytest.raises(ValueError, match="not a rotation"):
        ref.equations(0.0, [0, 0, 0, *(2 * np.eye(3)).ravel()], np.zeros(6), p)
