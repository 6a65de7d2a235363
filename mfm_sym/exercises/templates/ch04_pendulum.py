"""Chapter 4, the planar pendulum: its exercises (ch04.pendulum.B, .M_star, .F_star, .theta_ddot and
.steps) are exercise files, ``mfm_sym/exercises/builtin/ch04_pendulum_*.toml`` (the format of
:mod:`mfm_sym.exercises.authoring`), with the same variants, keys and names as the Python
templates they replaced. The module stays so that the chapter list is complete."""
