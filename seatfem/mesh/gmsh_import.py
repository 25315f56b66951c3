"""Read the mesh of the current gmsh model into a :class:`~seatfem.mesh.Mesh`.

Physical groups carry the names: a 2D group becomes a part (one cell block), a 1D group becomes a
side set *and* a node set of the same name, a 0D group a node set. Node tags are renumbered
0..n−1 over the nodes that the cells use, in increasing tag order, so the same gmsh model always
gives the same arrays. Cells are made counter-clockwise and side-set edges are turned so that the
cell they bound lies on their left.
"""

from __future__ import annotations

import numpy as np

from seatfem.errors import InputError
from seatfem.mesh.cells import CellKind, kind_of_gmsh_type
from seatfem.mesh.geometry import areas_and_centroids
from seatfem.mesh.mesh import CellBlock, Mesh
from seatfem.mesh.topology import owner_on_left


def _reversing_permutation(kind: CellKind) -> np.ndarray:
    """Node order that turns a clockwise cell of ``kind`` counter-clockwise, shape (n_nodes,).

    Corners become (0, n_c−1, ..., 1); the mid-node of new edge k is that of old edge c'[k+1].
    """
    nc = kind.n_corners
    corners = [0] + list(range(nc - 1, 0, -1))
    perm = corners.copy()
    if kind.n_nodes > nc:
        perm += [nc + corners[(k + 1) % nc] for k in range(nc)]
    perm += list(range(len(perm), kind.n_nodes))          # quad9 centre stays last
    return np.asarray(perm)


def _group_elements(dim: int, tag: int) -> list[tuple[int, np.ndarray]]:
    """(gmsh element type, node tags (n_el, n_nodes)) of every entity in physical group (dim, tag)."""
    import gmsh

    out = []
    for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
        types, _, node_tags = gmsh.model.mesh.getElements(dim, int(entity))
        for t, nodes in zip(types, node_tags):
            n = gmsh.model.mesh.getElementProperties(int(t))[3]
            out.append((int(t), np.asarray(nodes, dtype=np.int64).reshape(-1, n)))
    return out


def _orient_edges(points: np.ndarray, blocks: list[CellBlock], edges: np.ndarray) -> np.ndarray:
    """Turn each boundary edge (m, 2) so that the cell it belongs to lies on its left."""
    return np.where(owner_on_left(points, blocks, edges)[:, None], edges, edges[:, ::-1])


def from_gmsh() -> Mesh:
    """The mesh of the current gmsh model (call between ``gmsh.initialize`` and ``finalize``).

    Returns
    -------
    Mesh
        One block per 2D physical group (the group's name is the part; a part must have a single
        cell type), a side set and a node set per 1D group, a node set per 0D group.
    """
    import gmsh

    tags, coords, _ = gmsh.model.mesh.getNodes()
    tags = np.asarray(tags, dtype=np.int64)
    xy = np.asarray(coords).reshape(-1, 3)[:, :2]
    raw_blocks, lines, vertices = [], {}, {}
    for dim, ptag in gmsh.model.getPhysicalGroups():
        name = gmsh.model.getPhysicalName(dim, ptag)
        elems = _group_elements(dim, ptag)
        if not elems:
            raise InputError(f"physical group {name!r} (dim {dim}) has no mesh elements: "
                             f"must be meshed")
        if dim == 2:
            types = {t for t, _ in elems}
            if len(types) != 1 or kind_of_gmsh_type(types.pop()) is None:
                raise InputError(f"part {name!r} has gmsh element types {sorted({t for t, _ in elems})}:"
                                 f" must be one supported type (tri3, quad4, tri6, quad8, quad9)")
            raw_blocks.append((name, kind_of_gmsh_type(elems[0][0]), np.vstack([e for _, e in elems])))
        elif dim == 1:
            lines[name] = np.vstack([e for _, e in elems])
        elif dim == 0:
            vertices[name] = np.concatenate([e.ravel() for _, e in elems])

    used = np.unique(np.concatenate([c.ravel() for _, _, c in raw_blocks]))
    lookup = np.full(tags.max() + 1, -1, dtype=np.int64)
    lookup[used] = np.arange(used.size)
    coordinate_of_tag = np.zeros((tags.max() + 1, 2))
    coordinate_of_tag[tags] = xy
    points = coordinate_of_tag[used]

    blocks = []
    for name, kind, cells in raw_blocks:
        cells = lookup[cells]
        area = areas_and_centroids(kind, points[cells])[0]
        cells = np.where((area < 0)[:, None], cells[:, _reversing_permutation(kind)], cells)
        blocks.append(CellBlock(kind.name, cells, name))
    side_sets, node_sets = {}, {}
    for name, elems in lines.items():
        nodes = lookup[elems]
        node_sets[name] = nodes.ravel()
        side_sets[name] = _orient_edges(points, blocks, nodes[:, :2])
    for name, nodes in vertices.items():
        node_sets[name] = lookup[nodes]
    for name, nodes in node_sets.items():
        if np.any(nodes < 0):
            raise InputError(f"node set {name!r} has nodes outside every part: must lie on a part")
    return Mesh(points, blocks, node_sets, side_sets)
