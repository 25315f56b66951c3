"""Evaluate a material kernel over blocks of points, and the memory layout of their outputs.

A batch can be cut into equal blocks of about ``block`` points (``round(n / block)`` of them,
so between ⅔ and 2 × block each: a short last block would cost a whole block's Python overhead
for a few points, and 5,000 points run as one block, not as 4,096 + 904). Blocks trade the
fixed cost of every numpy call, paid once per block, against the size of the temporaries. The
two kinds of call sit on either side of that trade (measured on a 2-core AMD EPYC VM with
1 MB of L2 a core; the results are bit-identical for every block size):

* the stress and the wave modulus (:data:`STRESS_BLOCK`, one block): the explicit step's hot
  path. With one block instead of 4096-point blocks the explicit increment of two bodies of 25k
  points each (50k elements) took ×0.87 the time, and of 50k points each ×0.89
  (``bench/explicit_ab.py``, five alternating rounds; other runs gave ×0.64–0.96 and
  ×0.73–0.81), with no page faults either way: a run's heap is warm;
* the stress with its tangent (:data:`TANGENT_BLOCK` = 4096 points): 81 values a point for the
  tangent alone. At 50k points one block took 1.15–1.6× as long as 4096-point blocks for each of
  the six plane-strain presets (``bench/material_throughput.py --tangent-block 0`` against the
  default, run one after the other), while for the stress alone 4096-point blocks took 1.2–1.6×
  as long as one block (``--stress-block 4096``).

A process's first calls find a cold heap: the first 50k-point SAF 6060 stress call touched
3,321 fresh pages as one block and 2,093 in 4096-point blocks (the bench's first line); after
that the heap is warm and the figures above hold. After the first block the kernels write
straight into the full outputs.

The outputs keep the shapes of the material interface — points first, ``(..., 3, 3)`` or
``(..., 6)`` — but are stored **component-major** (:func:`component_major_zeros`): in memory
the points run fastest, so ``P[..., i, j]`` is one contiguous run. The plane-strain kernels
read and write whole components (``P[..., 0, 1] = ...``), and on a point-major ``(n, 3, 3)``
array each of those is a stride-9 walk through memory (the push-forward of 5k points ran 2.5×
slower that way). The values are the same either way; only ``strides``
differ, and ``np.ascontiguousarray`` gives the point-major copy where one is needed.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from seatfem.errors import NumericalFailure
from seatfem.materials.kinematics import inverted_point

#: points per block of the stress and wave-modulus calls; None: one block (see the module docstring)
STRESS_BLOCK: int | None = None
#: points per block of the stress-and-tangent calls
TANGENT_BLOCK: int | None = 4096


def component_major_zeros(points: tuple[int, ...], components: tuple[int, ...],
                          dtype=np.float64) -> np.ndarray:
    """Zeros of shape ``points + components`` stored with the points innermost (of ``dtype``:
    the kernels keep the floating-point type of their input F, see :mod:`seatfem.model.body`).

    >>> P = component_major_zeros((5,), (3, 3))
    >>> P.shape, P[:, 0, 1].flags.c_contiguous
    ((5, 3, 3), True)
    """
    return _component_major(np.zeros, points, components, dtype)


def component_major_empty(points: tuple[int, ...], components: tuple[int, ...],
                          dtype=np.float64) -> np.ndarray:
    """:func:`component_major_zeros` uninitialised: for a kernel that writes every entry."""
    return _component_major(np.empty, points, components, dtype)


def _component_major(make, points, components, dtype) -> np.ndarray:
    c, p = len(components), len(points)
    storage = make(tuple(components) + tuple(points), dtype=dtype)
    return storage.transpose(tuple(range(c, c + p)) + tuple(range(c)))   # (np.moveaxis is slower)


def _output_like_block(result: np.ndarray, n: int) -> np.ndarray:
    """The full output ``(n,) + result.shape[1:]`` for a block's ``result``, in its layout
    (component-major and zero-filled when the block's points are innermost in memory, else
    uninitialised: the blocks write every entry)."""
    if result.ndim > 1 and result.strides[0] == result.itemsize and result.shape[0] > 1:
        return component_major_zeros((n,), result.shape[1:], result.dtype)
    return np.empty((n,) + result.shape[1:], dtype=result.dtype)


def _map_field(value, function):
    if value is None:
        return None
    if isinstance(value, bool):     # a flag about the arrays (ViscoelasticState.in_plane): the
        return False                # mapped or assembled arrays may not bear it out, so unknown
    if isinstance(value, tuple):
        return tuple(function(v) for v in value)
    return function(value)


def _map_state(state, function):
    """Apply ``function`` to every array of a state dataclass (fields are arrays, tuples of
    arrays, None, or a bool flag, which becomes False)."""
    if state is None:
        return None
    return dataclasses.replace(state, **{f.name: _map_field(getattr(state, f.name), function)
                                         for f in dataclasses.fields(state)})


def state_as(state, dtype):
    """``state`` (a material state dataclass, or None) with its arrays of floating-point type
    ``dtype``; arrays that already have it are kept, not copied.

    >>> from seatfem.materials.viscoelastic import ViscoelasticState
    >>> s = ViscoelasticState(np.zeros((2, 6)), None, (np.zeros((2, 6)),))
    >>> state_as(s, np.float32).arms[0].dtype
    dtype('float32')
    """
    return _map_state(state, lambda x: x.astype(dtype, copy=False))


def _store(out, result, block):
    """Write a block's result (array or state dataclass) into the full output."""
    if dataclasses.is_dataclass(result):
        for f in dataclasses.fields(result):
            value, target = getattr(result, f.name), getattr(out, f.name)
            if isinstance(value, tuple):
                for v, t in zip(value, target):
                    t[block] = v
            elif value is not None and not isinstance(value, bool):
                target[block] = value
    else:
        out[block] = result


def fill(out, results):
    """Copy a kernel's ``results`` into the preallocated ``out`` (same structure); return ``out``.

    For kernels that cannot write their outputs in place."""
    for o, r in zip(out, results):
        if r is not None:
            _store(o, r, slice(None))
    return out


def _view(output, block):
    if output is None:
        return None
    if dataclasses.is_dataclass(output):
        return _map_state(output, lambda x: x[block])
    return output[block]


def block_bounds(n: int, block: int | None) -> list[int]:
    """Boundaries ``[0, …, n]`` of ``max(1, round(n / block))`` blocks of (nearly) equal size
    (one block when ``block`` is None).

    >>> block_bounds(5000, 4096), block_bounds(3 * 4096, 4096)[1], block_bounds(10**6, None)
    ([0, 5000], 4096, [0, 1000000])
    """
    count = 1 if block is None else max(1, round(n / block))
    return [n * k // count for k in range(count + 1)]


def blockwise(kernel, F: np.ndarray, state, *args, block: int | None):
    """Run ``kernel(F_block, state_block, *args, out=None) -> tuple of outputs`` over blocks of
    about ``block`` points (:func:`block_bounds`; :data:`STRESS_BLOCK` or :data:`TANGENT_BLOCK`).

    The first block allocates the full outputs; later blocks receive views of them as ``out``
    and write their results there (a kernel that cannot, copies with :func:`fill`).

    Parameters
    ----------
    kernel : callable returning a tuple; each item is an array with the block's points leading,
        a state dataclass of such arrays (or tuples of arrays), or None
    F : (..., 3, 3) deformation gradients
    state : state dataclass with leading shape ``F.shape[:-2]``, or None

    Returns
    -------
    The kernel's outputs for all points, with the leading shape of F restored.
    """
    shape = F.shape[:-2]
    n = math.prod(shape)
    bounds = block_bounds(n, block)
    if len(bounds) == 2:
        return kernel(F, state, *args)
    flat_F = F.reshape((n, 3, 3))
    flat_state = _map_state(state, lambda x: x.reshape((n,) + x.shape[len(shape):]))
    outputs = None
    for start, stop in zip(bounds[:-1], bounds[1:]):
        block = slice(start, stop)
        views = None if outputs is None else [_view(o, block) for o in outputs]
        try:
            results = kernel(flat_F[block], _map_state(flat_state, lambda x: x[block]), *args, out=views)
        except NumericalFailure as error:
            if not hasattr(error, "point"):
                raise
            point = tuple(int(i) for i in np.unravel_index(start + error.point[0], shape))
            raise inverted_point(error.jacobian, point) from None
        if outputs is None:
            outputs = [None if r is None else
                       (_map_state(r, lambda x: _output_like_block(x, n)) if dataclasses.is_dataclass(r)
                        else _output_like_block(r, n)) for r in results]
            for out, r in zip(outputs, results):
                if r is not None:
                    _store(out, r, block)
    return tuple(_map_state(o, lambda x: x.reshape(shape + x.shape[1:])) if dataclasses.is_dataclass(o)
                 else (None if o is None else o.reshape(shape + o.shape[1:])) for o in outputs)
