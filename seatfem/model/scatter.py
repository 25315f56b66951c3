"""Element-to-global assembly by precomputed index maps (no Python loop over elements).

Global dof numbering is ``dof = 2 · node + component``. For a block of cells ``(n_el, n_en)``:

* vectors: every element entry ``f[i, a, e]`` (component-major, see
  :mod:`.element_kernels`) adds into ``f[2 · cells[e, a] + i]`` — one product with a
  precomputed 0/1 CSR matrix (rows: global dofs, columns: element entries), which sums each
  dof's entries in element order like ``np.bincount`` does, and measured ~25 % faster;
* matrices: the ``(2 n_en)²`` entries of each element matrix land at fixed positions of the
  CSR data array of the assembled matrix. Those positions are found once (sorting the
  ``(row, col)`` keys), so each assembly is one ``np.bincount`` that sums duplicates, plus
  the wrapping of ready-made ``indices`` / ``indptr`` arrays.

>>> import numpy as np
>>> s = Scatter(np.array([[0, 1], [1, 2]]), n_points=3)
>>> s.vector(np.ones((2, 2, 2)))[:, 0].tolist()   # (component, node, element)
[1.0, 2.0, 1.0]
>>> float(s.matrix(np.ones((2, 4, 4))).toarray()[2, 2])
2.0
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


class Scatter:
    """Index maps of one cell block into vectors ``(n_points, 2)`` and matrices
    ``(2 n_points, 2 n_points)``.

    Parameters
    ----------
    cells : (n_el, n_en) int
        Global node ids of each cell.
    n_points : int
        Number of mesh points (all of them, not only this block's).
    dtype : floating-point type of the element vectors :meth:`vector` sums (its sum runs in that
        type; the nodal vectors come back as float64).
    """

    def __init__(self, cells: np.ndarray, n_points: int, dtype=np.float64):
        n_el, n_en = cells.shape
        self.n_points = n_points
        dofs = (2 * cells[:, :, None] + np.arange(2)).reshape(n_el, 2 * n_en)   # (n_el, nd)
        self.vector_index = np.ascontiguousarray(np.moveaxis(
            dofs.reshape(n_el, n_en, 2), (0, 1, 2), (2, 1, 0))).ravel()     # order (i, a, e)
        n_dof = 2 * n_points
        n_values = self.vector_index.size
        self._vector_sum = sp.csr_matrix((np.ones(n_values, dtype=dtype),
                                          (self.vector_index, np.arange(n_values))),
                                         shape=(n_dof, n_values))
        rows = np.repeat(dofs, 2 * n_en, axis=1).ravel()
        cols = np.tile(dofs, (1, 2 * n_en)).ravel()
        keys, self.matrix_index = np.unique(rows * n_dof + cols, return_inverse=True)
        self.indices = (keys % n_dof).astype(np.int32 if n_dof < 2**31 else np.int64)
        counts = np.bincount(keys // n_dof, minlength=n_dof)
        self.indptr = np.concatenate([[0], np.cumsum(counts)]).astype(self.indices.dtype)
        self.nnz = keys.size

    def vector(self, element_vectors: np.ndarray) -> np.ndarray:
        """Sum component-major element vectors ``(2, n_en, n_el)`` into nodal vectors
        ``(n_points, 2)``."""
        nodal = self._vector_sum @ element_vectors.ravel()
        return nodal.astype(np.float64, copy=False).reshape(self.n_points, 2)

    def matrix(self, element_matrices: np.ndarray) -> sp.csr_matrix:
        """Sum ``(n_el, 2 n_en, 2 n_en)`` element matrices (rows/cols ordered ``2 a + i``)
        into a CSR matrix ``(2 n_points, 2 n_points)``."""
        data = np.bincount(self.matrix_index, weights=element_matrices.ravel(), minlength=self.nnz)
        n = 2 * self.n_points
        return sp.csr_matrix((data, self.indices, self.indptr), shape=(n, n))
