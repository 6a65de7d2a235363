"""Single-state calls of a compiled library without ctypes: a small CPython extension, built once.

A bound library's single call (``cm.bind(p).accelerations(t, q, u)``) copies the state into a work
buffer and calls the model's C through ctypes; the ctypes call, numpy's slice assignments, the output
copy and a lock cost more than the C of a small robot. :func:`single_caller` wraps the same C function
and work layout in an extension type whose call reads ``t`` and the float64 arrays straight into its own
work buffer, calls the C and returns a new array, all while holding the GIL (so no lock).
Any argument it does not take as given (a list, another dtype or shape, keywords) or a C error gives
``None``, and the caller takes its general path, which checks and explains.

The extension is compiled with the C compiler of :mod:`mfm_sym.numeric.build` against this Python's and
numpy's headers, cached like the model libraries (keyed by the Python ABI and numpy's version). Where the
headers or the compiler are missing, or ``MFM_NO_FASTCALL`` is set, :func:`single_caller` returns None
and the ctypes path serves.
"""

from __future__ import annotations

import ctypes
import importlib.machinery
import importlib.util
import os
import sysconfig
from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["single_caller"]

_SOURCE = r"""/* mfm_sym: single-state calls of a compiled model (Python ABI %(abi)s, numpy %(numpy)s) */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stddef.h>
#include <string.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>

typedef int (*kernel_t)(double *);

typedef struct {
  PyObject_HEAD
  vectorcallfunc vectorcall;
  kernel_t fn;
  double *w;      /* the work buffer, owned by `keep` */
  PyObject *keep;
  Py_ssize_t it, io, no, nin, off[2], len[2];
} Caller;

/* a native float64 vector of length n, copied into dst; 0 if `a` is anything else */
static int take(PyObject *a, double *dst, Py_ssize_t n) {
  if (!PyArray_CheckExact(a)) return 0;
  PyArrayObject *x = (PyArrayObject *)a;
  if (PyArray_TYPE(x) != NPY_DOUBLE || PyArray_NDIM(x) != 1 || PyArray_DIM(x, 0) != n ||
      !PyArray_ISNOTSWAPPED(x) || !PyArray_ISALIGNED(x)) return 0;
  const npy_intp s = PyArray_STRIDE(x, 0);
  const char *p = PyArray_BYTES(x);
  if (s == (npy_intp)sizeof(double)) memcpy(dst, p, (size_t)n * sizeof(double));
  else for (Py_ssize_t i = 0; i < n; ++i) dst[i] = *(const double *)(p + i * s);
  return 1;
}

static PyObject *call(PyObject *self, PyObject *const *args, size_t nargsf, PyObject *kwnames) {
  Caller *c = (Caller *)self;
  if (kwnames != NULL || PyVectorcall_NARGS(nargsf) != 1 + c->nin) Py_RETURN_NONE;
  PyObject *t = args[0];
  double tv;
  if (PyFloat_Check(t)) tv = PyFloat_AS_DOUBLE(t);
  else if (PyLong_CheckExact(t)) {
    tv = PyLong_AsDouble(t);
    if (tv == -1.0 && PyErr_Occurred()) { PyErr_Clear(); Py_RETURN_NONE; }
  } else Py_RETURN_NONE;
  for (Py_ssize_t k = 0; k < c->nin; ++k)
    if (!take(args[1 + k], c->w + c->off[k], c->len[k])) Py_RETURN_NONE;
  c->w[c->it] = tv;
  if (c->fn(c->w) != -1) Py_RETURN_NONE;
  npy_intp dims[1] = {c->no};
  PyObject *out = PyArray_SimpleNew(1, dims, NPY_DOUBLE);
  if (out != NULL) memcpy(PyArray_DATA((PyArrayObject *)out), c->w + c->io, (size_t)c->no * sizeof(double));
  return out;
}

static void dealloc(PyObject *self) {
  Py_XDECREF(((Caller *)self)->keep);
  Py_TYPE(self)->tp_free(self);
}

static PyTypeObject CallerType = {
  PyVarObject_HEAD_INIT(NULL, 0)
  .tp_name = "mfm_fastcall.Caller",
  .tp_basicsize = sizeof(Caller),
  .tp_dealloc = dealloc,
  .tp_vectorcall_offset = offsetof(Caller, vectorcall),
  .tp_call = PyVectorcall_Call,
  .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_HAVE_VECTORCALL,
  .tp_doc = "call(t, *arrays): the kernel's output as a new array, or None",
};

/* caller(kernel address, work array, t index, output offset, output length, (offset, length) per input) */
static PyObject *make(PyObject *mod, PyObject *args) {
  unsigned long long fn;
  PyObject *work;
  Py_ssize_t it, io, no, o0, l0, o1 = 0, l1 = -1;
  (void)mod;
  if (!PyArg_ParseTuple(args, "KO!nnnnn|nn", &fn, &PyArray_Type, &work, &it, &io, &no, &o0, &l0, &o1, &l1))
    return NULL;
  PyArrayObject *w = (PyArrayObject *)work;
  if (PyArray_TYPE(w) != NPY_DOUBLE || !PyArray_IS_C_CONTIGUOUS(w) || !PyArray_ISWRITEABLE(w)) {
    PyErr_SetString(PyExc_ValueError, "the work buffer must be a writeable, contiguous float64 array");
    return NULL;
  }
  const Py_ssize_t size = PyArray_SIZE(w);
  if (it < 0 || it >= size || io < 0 || io + no > size || o0 < 0 || o0 + l0 > size || o1 < 0 || o1 + l1 > size) {
    PyErr_SetString(PyExc_ValueError, "an offset lies outside the work buffer");
    return NULL;
  }
  Caller *c = PyObject_New(Caller, &CallerType);
  if (c == NULL) return NULL;
  c->vectorcall = call;
  c->fn = (kernel_t)(size_t)fn;
  c->w = (double *)PyArray_DATA(w);
  Py_INCREF(work);
  c->keep = work;
  c->it = it; c->io = io; c->no = no;
  c->off[0] = o0; c->len[0] = l0; c->off[1] = o1; c->len[1] = l1 < 0 ? 0 : l1;
  c->nin = l1 < 0 ? 1 : 2;
  return (PyObject *)c;
}

static PyMethodDef methods[] = {{"caller", make, METH_VARARGS, "a Caller of a kernel on a work buffer"},
                                {NULL, NULL, 0, NULL}};
static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "mfm_fastcall", NULL, -1, methods,
                                    NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit_mfm_fastcall(void) {
  import_array();
  if (PyType_Ready(&CallerType) < 0) return NULL;
  return PyModule_Create(&module);
}
"""

_MODULE: list = []  # [module or None], once per process


def _extension():
    if _MODULE:
        return _MODULE[0]
    _MODULE.append(None)
    if os.environ.get("MFM_NO_FASTCALL"):
        return None
    from .build import BuildError, CompilerNotFoundError, build_library

    includes = [sysconfig.get_paths()["include"], np.get_include()]
    if not os.path.exists(os.path.join(includes[0], "Python.h")):
        return None
    source = _SOURCE % {"abi": sysconfig.get_config_var("SOABI") or "", "numpy": np.__version__}
    try:
        path, _ = build_library(source, "mfm_fastcall", include_dirs=includes)
        loader = importlib.machinery.ExtensionFileLoader("mfm_fastcall", str(path))
        spec = importlib.util.spec_from_file_location("mfm_fastcall", str(path), loader=loader)
        module = importlib.util.module_from_spec(spec)
        loader.exec_module(module)
    except (BuildError, CompilerNotFoundError, ImportError, OSError):
        return None
    _MODULE[0] = module
    return module


def single_caller(kernel, work: np.ndarray, t_index: int, output: tuple[int, int],
                  inputs: Sequence[tuple[int, int]]) -> Callable | None:
    """``call(t, *arrays)``: the ctypes function ``kernel`` (``int f(double *w)``, -1 on success) on the
    float64 buffer ``work``: each array copied to its ``(offset, length)`` of ``inputs``, ``t`` to
    ``work[t_index]``, the result the ``(offset, length)`` of ``output`` as a new array; None for
    arguments it does not take or a C error. None when the extension is unavailable."""
    module = _extension()
    if module is None or not 1 <= len(inputs) <= 2:
        return None
    address = ctypes.cast(kernel, ctypes.c_void_p).value
    flat = [x for pair in inputs for x in pair]
    return module.caller(address, work, t_index, output[0], output[1], *flat)
