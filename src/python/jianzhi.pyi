"""jianzhi: parametric Chinese paper-cut patterns cut into 3D meshes as real holes.

Type stub of the compiled module (src/python/module.cpp); docs/python.md describes it.
"""
import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

#: A scene file's path, or a dict in the scene file's format whose "mesh" is a path or
#: {"vertices": V, "faces": F} (numpy arrays).
Scene = Union[str, os.PathLike, Dict[str, Any]]

class Error(Exception):
    """A jianzhi error: the command line's message, key path and class."""
    message: str
    key: Optional[str]
    code: str
    error_class: str  # "user", "environment" or "bug"
    exit_code: int    # 2, 3 or 1
    def __init__(self, message: str, key: Optional[str] = ..., code: str = ..., error_class: str = ...,
                 exit_code: int = ...) -> None: ...

class InputError(Error, ValueError):
    """Input the user can fix (exit status 2)."""

class EnvironmentFailure(Error, RuntimeError):
    """A missing device or program (exit status 3)."""

class InternalError(Error, RuntimeError):
    """A bug in jianzhi (exit status 1)."""

def patterns(buildable_ranges: bool = ...) -> List[Dict[str, Any]]:
    """The pattern schema, as `jianzhi patterns --json` prints it; buildable_ranges=False leaves
    out "buildable_at_defaults" (its search is most of the cost)."""

def read_mesh(path: Union[str, os.PathLike]) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int32]]:
    """A mesh file as jianzhi reads it: (vertices n x 3, faces m x 3), face i = the file's face i."""

def pattern_outline(pattern: str, params: Optional[Dict[str, float]] = ...) -> List[npt.NDArray[np.float64]]:
    """The pattern's motif loops (k x 2 each, pattern units, +y up), not united: what a tool draws
    while placing. Raises InputError for patterns that need points or a region."""

class Session:
    """A base mesh and the incremental engine cutting a document into it."""
    def __init__(self, scene: Scene, keep_going: bool = False) -> None: ...
    def update(self, scene: Scene, keep_going: Optional[bool] = None) -> Dict[str, float]:
        """Brings the cut mesh to a new document, re-cutting only what the edit reaches."""
    @property
    def vertices(self) -> npt.NDArray[np.float64]:
        """Cut mesh vertices, n x 3, read-only view of a snapshot (valid after later updates)."""
    @property
    def faces(self) -> npt.NDArray[np.int32]:
        """Cut mesh triangles, m x 3, read-only view."""
    @property
    def face_source(self) -> npt.NDArray[np.int32]:
        """Per face, the base mesh face it lies in."""
    @property
    def rim(self) -> npt.NDArray[np.uint8]:
        """Per vertex 1 on a rim (an edge of one face only), else 0."""
    @property
    def edges(self) -> npt.NDArray[np.int32]:
        """The undirected edges, E x 2 (smaller vertex first)."""
    @property
    def corner_edges(self) -> npt.NDArray[np.int32]:
        """Per face corner k, the edge from corner k to k + 1 (index into edges)."""
    def live_arrays(self) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int32], npt.NDArray[np.int32],
                                   npt.NDArray[np.int32]]:
        """(vertices, faces, edges, corner_edges) in the engine's own order, without compaction."""
    def live_face_source(self) -> npt.NDArray[np.int32]:
        """Per face of live_arrays' faces, the base mesh face it lies in."""
    def live_vertex_source(self) -> npt.NDArray[np.int32]:
        """Per vertex of live_arrays' vertices, the base mesh vertex it is, or -1 (made by a cut)."""
    @property
    def anchors(self) -> List[Optional[Dict[str, Any]]]:
        """Per placement its anchor on the base mesh as cut (pixel anchors resolved)."""
    @property
    def status(self) -> List[Dict[str, Any]]:
        """Per placement: {"cut", "error", "report", "partner_report", "mirror_plane"}."""
    @property
    def last_update(self) -> Dict[str, float]:
        """{"undone", "recut", "kept", "failed_kept", "ms"} of the last cut."""
    @property
    def keep_going(self) -> bool: ...
    def __len__(self) -> int: ...
    def export(self, path: Union[str, os.PathLike], thickness: Optional[float] = None) -> str:
        """Writes the cut mesh (.obj .ply .gltf .glb); thickness > 0: the paper shell."""
    def export_cut_svgs(self, folder: Union[str, os.PathLike], mm_per_unit: float = 1.0) -> List[str]:
        """One cut SVG per cut placement, as `jianzhi apply --svg`."""
    def render(self, path: Optional[Union[str, os.PathLike]] = None) -> Optional[npt.NDArray[np.uint8]]:
        """The cut mesh at the document's camera in its look: a PNG at path, or an h x w x 4 array."""
    def closest_anchor(self, point: Sequence[float]) -> Dict[str, Any]:
        """{"face", "barycentric", "distance"}: the base mesh point nearest point."""
    def anchor_point(self, anchor: Dict[str, Any]) -> Tuple[float, float, float]:
        """The base mesh point an anchor names (barycentrics in jianzhi's corner order)."""

def pick(scene: Scene, pixel: Sequence[float]) -> Dict[str, Any]:
    """The surface point under a pixel of the scene's camera: {"triangle", "world", "depth",
    "barycentric", "anchor"}."""

def render(scene: Scene, path: Optional[Union[str, os.PathLike]] = None,
           keep_going: bool = False) -> Optional[npt.NDArray[np.uint8]]:
    """Cuts and renders a scene: a PNG at path, or an h x w x 4 RGBA array."""
