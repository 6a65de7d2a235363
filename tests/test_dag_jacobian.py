"""Forward-mode Jacobians on the common-subexpression graph (mfm_sym.dag_jacobian).

Reference: sympy's ``Matrix.jacobian`` of the same outputs, compared symbolically (the difference
simplifies to 0) on small expressions and numerically at random points on a derived model's
equations; the model-level Jacobians are also checked against central differences in
tests/test_linearization.py.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from mfm_sym import derive, models
from mfm_sym.dag_jacobian import jacobian_graph

x, y, z, c = sp.symbols("x y z c", real=True)


def test_the_graph_gives_sympys_derivatives_of_shared_subexpressions():
    shared = sp.sin(x * y) + sp.exp(z) * sp.cos(x)
    outputs = [shared**2 * c, shared * sp.sqrt(1 + y**2), sp.atan2(y, x) + c, sp.Integer(3)]
    variables = [x, y, z]
    graph = jacobian_graph(outputs, variables)
    reference = sp.Matrix(outputs).jacobian(variables)
    entries = [e for row in graph.rows for e in row]
    got = sp.Matrix(len(outputs), len(variables), graph.substituted(entries))
    assert (got - reference).applyfunc(sp.simplify) == sp.zeros(len(outputs), len(variables))
    assert graph.rows[3] == [0, 0, 0] and graph.rows[2][2] == 0  # constants and absent variables: exact zeros


def test_lambdify_with_the_graph_evaluates_the_needed_statements_only():
    outputs = [sp.sin(x) * sp.cos(y), sp.cos(y) ** 2]
    graph = jacobian_graph(outputs, [x])
    entries = [row[0] for row in graph.rows]
    statements, same = graph.cse(entries)
    assert same == entries and len(statements) <= len(graph.statements)
    f = sp.lambdify([x, y], entries, cse=graph.cse)
    assert np.allclose(f(0.3, 0.7), [np.cos(0.3) * np.cos(0.7), 0.0], rtol=1e-15)


def test_bad_variables_and_clashing_names_are_refused():
    with pytest.raises(ValueError, match="distinct symbols"):
        jacobian_graph([x], [x, x])
    with pytest.raises(ValueError, match="distinct symbols"):
        jacobian_graph([x], [x + 1])
    with pytest.raises(ValueError, match="already use names"):
        jacobian_graph([sp.Symbol("_jx0") * x], [x])


@pytest.mark.parametrize("name", ["heavy_top", "two_link_arm"])
def test_model_jacobians_equal_the_symbolic_jacobian_at_random_states(name):
    """The blocks Jr_y, Jr_w, Jqd_y, Jqd_w from the graph equal Matrix.jacobian's (``expressions``)."""
    jac = derive(models.ready_model(name)).linear
    graph, entries = jac.graph
    ex = jac.expressions
    reference = [e for k in ("Jr_y", "Jr_w", "Jqd_y", "Jqd_w") for e in ex[k]]
    assert len(entries) == len(reference)
    from_graph = sp.lambdify(jac.arguments, entries, modules="math", cse=graph.cse)
    from_tree = sp.lambdify(jac.arguments, reference, modules="math", cse=True)
    rng = np.random.default_rng(11)
    for _ in range(5):
        point = rng.uniform(0.2, 1.5, len(jac.arguments)) * rng.choice([-1, 1], len(jac.arguments))
        a, b = np.array(from_graph(*point)), np.array(from_tree(*point))
        assert np.max(np.abs(a - b)) <= 1e-12 * max(1.0, np.max(np.abs(b)))
