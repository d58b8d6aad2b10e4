"""Linearization of the blade residual by forward-mode dual numbers.

Trim, stability and modes all use the linearization of the one residual, never a second
hand-written one.  The assembled Jacobians (``BeamModel.jacobians``,
:func:`nodal_jacobians`) differentiate the pointwise nodal densities by forward mode
(:class:`Dual`: the value once, the derivatives with respect to every nodal input
alongside it), exact to round-off, from the same residual code.  The tests check them
against complex step, ``dR/dq = Im R(q + i h e_k) / h``, exact to round-off for any
analytic residual too (Squire & Trapp, SIAM Review 40, 1998; Martins, Sturdza & Alonso,
ACM TOMS 29, 2003), in its batched form in ``tests/reference/complex_step.py``.
"""

from __future__ import annotations

import numpy as np


class _RecordingDict(dict):
    """A dict that records which keys are read."""

    def __init__(self, data):
        super().__init__(data)
        self.read = set()

    def __getitem__(self, key):
        self.read.add(key)
        return super().__getitem__(key)


def inputs_read(fun, z: dict) -> set:
    """Names of the entries of ``z`` that ``fun(z)`` reads (one evaluation).

    A check on the densities: the nodal linearizations seed every input that has a
    ``dz/dx`` as a :class:`Dual`, so an input a density starts to read gets its
    derivative without a hand-kept list, and one it does not read costs nothing.
    """
    recorder = _RecordingDict(z)
    fun(recorder)
    return recorder.read


def nodal_jacobians(fun, z: dict, dz: dict, wrt=("q", "qd", "qdd")) -> dict:
    """Exact ``d fun / dx`` of a pointwise density of the nodal inputs ``z``.

    ``fun(z) -> (..., nodes, c)`` (e.g. root-load densities); ``dz[x][b]`` is
    ``dz_b/dx`` as ``(..., n_dof, nodes)``.  ``fun`` is evaluated once, every input some
    ``x`` moves seeded as a :class:`Dual` (so ``fun`` must be written with the NumPy
    functions :class:`Dual` supports), and the result is assembled as
    ``sum_b (df/dz_b)^T (dz_b/dx)^T`` by matrix products.

    Returns ``{x: (..., c, n_dof)}``.
    """
    names = sorted({b for x in wrt for b in dz[x]})
    res = dual_derivatives(fun, z, names)
    deriv = {}
    if isinstance(res, Dual):
        for name in names:
            if name in res.d:
                deriv[name] = np.swapaxes(res.derivative(name), -1, -2)  # (..., c, nodes)
    out = {}
    for x in wrt:
        total = 0.0
        for name, e in dz[x].items():
            if name in deriv:
                total = total + deriv[name] @ np.swapaxes(e, -1, -2)
        out[x] = total
    return out


class Dual:
    """A real array with first derivatives along named directions (forward-mode AD).

    ``Dual(value, {name: d value / d name})``; the derivatives broadcast against the
    value (a seed's is the scalar 1).  NumPy's arithmetic ufuncs and ``sin, cos, sqrt,
    exp, arctan``, ``np.stack`` and ``np.where`` propagate them by the chain rule, exact
    to round-off like the complex step, but in one pass for every direction at once and
    without recomputing the parts that depend on none.  ``np.real`` drops the
    derivatives, as it drops a complex step's imaginary part; comparisons compare the
    values.  Any other NumPy function, or a conversion to an array, raises ``TypeError``
    rather than losing the derivatives silently.
    """

    __slots__ = ("d", "value")
    __array_priority__ = 1000

    def __init__(self, value, d):
        self.value = value
        self.d = d

    @classmethod
    def seed(cls, value, name):
        """``value`` as the independent variable ``name``."""
        return cls(value, {name: 1.0})

    def derivative(self, name):
        """``d self / d name`` at the value's shape (zeros if it does not depend on it)."""
        return np.broadcast_to(self.d.get(name, 0.0), np.shape(self.value))

    @property
    def real(self):
        """The value without its derivatives."""
        return self.value

    @property
    def shape(self):
        """Shape of the value."""
        return np.shape(self.value)

    @property
    def ndim(self):
        """Number of dimensions of the value."""
        return np.ndim(self.value)

    def __array__(self, dtype=None, copy=None):
        raise TypeError("a Dual cannot become a plain array (its derivatives would be lost)")

    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        rule = _RULES.get(ufunc)
        if method != "__call__" or kwargs or rule is None:
            return NotImplemented
        values = [x.value if isinstance(x, Dual) else x for x in inputs]
        out = ufunc(*values)
        if rule is _VALUES:
            return out
        return Dual(out, rule(out, values, [x.d if isinstance(x, Dual) else {} for x in inputs]))

    def __array_function__(self, func, types, args, kwargs):
        impl = _FUNCTIONS.get(func)
        return NotImplemented if impl is None else impl(*args, **kwargs)

    def __add__(self, other):
        return np.add(self, other)

    def __radd__(self, other):
        return np.add(other, self)

    def __sub__(self, other):
        return np.subtract(self, other)

    def __rsub__(self, other):
        return np.subtract(other, self)

    def __mul__(self, other):
        return np.multiply(self, other)

    def __rmul__(self, other):
        return np.multiply(other, self)

    def __truediv__(self, other):
        return np.true_divide(self, other)

    def __rtruediv__(self, other):
        return np.true_divide(other, self)

    def __pow__(self, other):
        return np.power(self, other)

    def __neg__(self):
        return np.negative(self)

    def __pos__(self):
        return self


def _scaled(d, factor):
    return {k: factor * v for k, v in d.items()}


def _combine(da, fa, db, fb):
    """``fa da + fb db`` (``fa`` or ``fb`` None: that term absent)."""
    out = {} if fa is None else _scaled(da, fa)
    if fb is not None:
        for k, v in db.items():
            out[k] = out[k] + fb * v if k in out else fb * v
    return out


def _add(out, x, d):
    res = dict(d[0])
    for k, v in d[1].items():
        res[k] = res[k] + v if k in res else v
    return res


def _subtract(out, x, d):
    res = dict(d[0])
    for k, v in d[1].items():
        res[k] = res[k] - v if k in res else -v
    return res


def _multiply(out, x, d):
    return _combine(d[0], x[1] if d[0] else None, d[1], x[0] if d[1] else None)


def _divide(out, x, d):
    inv = 1.0 / x[1]
    return _combine(d[0], inv if d[0] else None, d[1], -out * inv if d[1] else None)


def _power(out, x, d):
    if d[1]:
        raise TypeError("Dual: only constant exponents are supported")
    return _scaled(d[0], x[1] * x[0] ** (x[1] - 1))


def _unary(derivative):
    return lambda out, x, d: _scaled(d[0], derivative(out, x[0]))


_VALUES = object()  # marks ufuncs of the values only (comparisons)
_RULES = {
    np.add: _add,
    np.subtract: _subtract,
    np.multiply: _multiply,
    np.true_divide: _divide,
    np.power: _power,
    np.negative: _unary(lambda out, a: -1.0),
    np.positive: _unary(lambda out, a: 1.0),
    np.square: _unary(lambda out, a: 2.0 * a),
    np.sin: _unary(lambda out, a: np.cos(a)),
    np.cos: _unary(lambda out, a: -np.sin(a)),
    np.sqrt: _unary(lambda out, a: 0.5 / out),
    np.exp: _unary(lambda out, a: out),
    np.arctan: _unary(lambda out, a: 1.0 / (1.0 + a * a)),
    **dict.fromkeys(
        (np.greater, np.greater_equal, np.less, np.less_equal, np.equal, np.not_equal),
        _VALUES,
    ),
}


def _real(x):
    return x.value if isinstance(x, Dual) else np.real(x)


def _stack(arrays, axis=0):
    arrays = list(arrays)
    values = [a.value if isinstance(a, Dual) else np.asarray(a) for a in arrays]
    out = np.stack(np.broadcast_arrays(*values), axis=axis)
    names = {k for a in arrays if isinstance(a, Dual) for k in a.d}
    shape = np.broadcast_shapes(*(np.shape(v) for v in values))
    d = {}
    for k in names:
        parts = [a.d.get(k, 0.0) if isinstance(a, Dual) else 0.0 for a in arrays]
        d[k] = np.stack([np.broadcast_to(p, shape) for p in parts], axis=axis)
    return Dual(out, d)


def _where(condition, x, y):
    cond = np.asarray(condition)
    xv, yv = (a.value if isinstance(a, Dual) else a for a in (x, y))
    dx, dy = (a.d if isinstance(a, Dual) else {} for a in (x, y))
    return Dual(
        np.where(cond, xv, yv),
        {k: np.where(cond, dx.get(k, 0.0), dy.get(k, 0.0)) for k in {*dx, *dy}},
    )


_FUNCTIONS = {np.real: _real, np.stack: _stack, np.where: _where}


def dual_derivatives(fun, z: dict, names) -> tuple:
    """``fun(z)`` with the inputs ``names`` seeded as :class:`Dual` (one evaluation).

    Returns ``fun``'s output; each :class:`Dual` in it holds its derivatives with respect
    to those inputs.
    """
    zd = dict(z)
    for name in names:
        zd[name] = Dual.seed(z[name], name)
    return fun(zd)
