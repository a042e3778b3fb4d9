"""The Pythonic layer over the raw ABI: World, Character, Pose, BodyTransforms and module-level
functions. Every default comes from the library's rc_default_*() calls; every failure raises
:class:`ReactCError` with the library's result code and message.

Arrays (pose rotations, positions, body transforms, every array field of a struct such as
``state.com``) are numpy views onto the ctypes structs: writing to them writes the struct, no
copies. With ``REACT_C_NO_NUMPY=1`` in the environment (or without numpy) they are plain lists
(copies), and assigning a whole property or field still writes the struct.
"""
from __future__ import annotations

import ctypes
import os
import sys
import traceback
import weakref
from ctypes import byref, c_double, c_float, c_int32, c_uint32
from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence, Union

from . import _arrays
from . import _native as N
from .constants import BODY_COUNT, JOINT_COUNT, LOG_WARNING, SPACE_WORLD, Phase
from .errors import ReactCError

np = _arrays.np
#: True when arrays are numpy views (False: plain lists).
HAVE_NUMPY: bool = _arrays.HAVE_NUMPY

Vector = Sequence[float]
BodyRef = Union[int, str]

# ---------------------------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------------------------


def _decode(raw: Optional[bytes]) -> str:
    return raw.decode("utf-8", "replace") if raw else ""


_view = _arrays.view
_assign = _arrays.assign


def _floats(values: Optional[Vector], n: int, what: str) -> Optional[ctypes.Array]:
    """A c_float[n] from a sequence (None stays None: a NULL pointer)."""
    if values is None:
        return None
    seq = [float(v) for v in (values.tolist() if hasattr(values, "tolist") else values)]
    if len(seq) != n:
        raise ValueError(f"{what}: expected {n} values, got {len(seq)}")
    return (c_float * n)(*seq)


def set_fields(struct: ctypes.Structure, fields: Dict[str, Any]) -> ctypes.Structure:
    """Sets struct fields by name; arrays take sequences, nested structs take dicts.

    Unknown names raise TypeError (a typo must not pass silently). Returns the struct.
    """
    names = {f[0]: f[1] for f in struct._fields_}
    for key, value in fields.items():
        if key not in names:
            raise TypeError(f"{type(struct).__name__} has no field {key!r}")
        current = getattr(struct, key)
        if isinstance(current, ctypes.Structure):
            if isinstance(value, ctypes.Structure):
                setattr(struct, key, value)
            else:
                set_fields(current, dict(value))
        else:
            setattr(struct, key, value)
    return struct


def _handle_copy(h: N._Handle) -> N._Handle:
    return type(h)(h.index1, h.generation)


# ---------------------------------------------------------------------------------------------
# module-level functions
# ---------------------------------------------------------------------------------------------


def version() -> int:
    """The library's version as (major << 16) | (minor << 8) | patch (rc_version)."""
    return int(N.rc_version())


def version_string() -> str:
    """The library's version text, e.g. "0.1.0" (rc_version_string)."""
    return _decode(N.rc_version_string())


def build_info() -> str:
    """ODE version and precision, compiler, build type (rc_build_info)."""
    return _decode(N.rc_build_info())


def result_string(code: int) -> str:
    """The name of a result code, e.g. "RC_ERR_INVALID_HANDLE" (rc_result_string)."""
    return _decode(N.rc_result_string(code))


def last_error() -> str:
    """The message of the last failed call on this thread (rc_last_error); "" after a success.

    Note: calls made by this binding replace it; a raised ReactCError carries its own copy.
    """
    return _decode(N.rc_last_error())


LogFn = Callable[[int, str], None]
_log_keepalive: Optional[Any] = None  # the ctypes thunk must outlive its registration


def set_log_callback(fn: Optional[LogFn], max_level: int = LOG_WARNING) -> None:
    """Sets the process-wide log callback ``fn(level, message)`` (None turns logging off) and
    the most verbose level passed to it (RC_LOG_*). Exceptions in fn are printed, not raised
    into the library."""
    global _log_keepalive
    if fn is None:
        thunk = N.rc_log_fn()  # NULL
    else:

        def trampoline(level: int, message: Optional[bytes], _user: Optional[int]) -> None:
            try:
                fn(int(level), _decode(message))
            except BaseException:  # never unwind into C
                traceback.print_exc(file=sys.stderr)

        thunk = N.rc_log_fn(trampoline)
    N.rc_set_log_callback(thunk, None, max_level)
    _log_keepalive = thunk if fn is not None else None


def phase_name(phase: int) -> str:
    """The library's name of a phase (rc_phase_name): "KINEMATIC", "REACTING", "BLENDING",
    "FALLEN", "GETTING_UP"; "?" for a value that is not a phase (the C function returns "")."""
    return _decode(N.rc_phase_name(int(phase))) or "?"


def event_name(event_type: int) -> str:
    """The library's name of an event type (rc_event_name): "REACT", "LIFT", "PLANT",
    "RECOVERED", "KINEMATIC", "FELL", "RESET", "ABSORBED", "AT_REST", "GET_UP", "HIT"; "?" for
    any other value (C: "")."""
    return _decode(N.rc_event_name(int(event_type))) or "?"


def body_parent(body: int) -> int:
    """The parent body of a body (-1 for the pelvis or out of range)."""
    return int(N.rc_body_parent(body))


def body_name(body: int) -> str:
    """The body's name ("pelvis" ... "right_foot"), or "" out of range."""
    return _decode(N.rc_body_name(body))


def joint_name(joint: int) -> str:
    """The joint's name ("waist" ... "right_ankle"), or "" out of range."""
    return _decode(N.rc_joint_name(joint))


def body_from_name(name: Optional[str]) -> int:
    """The body index for a body name or alias ("belly", "left_hand", ...).

    Raises ReactCError(RC_ERR_UNKNOWN_NAME) for anything else (RC_ERR_NULL_ARGUMENT for None).
    """
    out = c_int32(-1)
    N.rc_body_from_name(None if name is None else name.encode("utf-8"), byref(out))
    return out.value


def joint_dof(joint: int) -> int:
    """Degrees of freedom of a joint (1 or 2), or 0 out of range."""
    return int(N.rc_joint_dof(joint))


def joint_limits(joint: int) -> List[float]:
    """[lo_x, hi_x, lo_2, hi_2] in radians (the second pair 0 for 1-DOF joints)."""
    out = (c_float * 4)()
    N.rc_joint_limits(joint, out)
    return list(out)


def _resolve_body(body: BodyRef) -> int:
    return body_from_name(body) if isinstance(body, str) else int(body)


def default_world_def(**fields: Any) -> N.rc_world_def:
    """rc_default_world_def(), with the given fields changed."""
    return set_fields(N.rc_default_world_def(), fields)


def default_shape_def(**fields: Any) -> N.rc_shape_def:
    """rc_default_shape_def(), with the given fields changed."""
    return set_fields(N.rc_default_shape_def(), fields)


def default_params(**fields: Any) -> N.rc_params:
    """rc_default_params(), with the given fields changed."""
    return set_fields(N.rc_default_params(), fields)


def default_character_def(**fields: Any) -> N.rc_character_def:
    """rc_default_character_def(), with the given fields changed."""
    return set_fields(N.rc_default_character_def(), fields)


def resolve_proportions(definition: Optional[N.rc_character_def] = None, **fields: Any) -> N.rc_proportions:
    """The proportions a character def resolves to (zero fields derived from its height)."""
    d = definition.copy() if definition is not None else N.rc_default_character_def()
    set_fields(d, fields)
    out = N.rc_proportions()
    N.rc_resolve_proportions(byref(d), byref(out))
    return out


def struct_size(name: str) -> int:
    """sizeof the named public struct in the loaded library, or -1 if unknown."""
    return int(N.rc_struct_size(name.encode("ascii")))


def struct_offset(name: str, field: str) -> int:
    """offsetof a field of a public struct in the loaded library, or -1 if unknown."""
    return int(N.rc_struct_offset(name.encode("ascii"), field.encode("ascii")))


# ---------------------------------------------------------------------------------------------
# Pose and body transforms
# ---------------------------------------------------------------------------------------------


class Pose:
    """The paper's pose M(t): root placement plus each joint's child-relative-to-parent rotation.

    Wraps an ``rc_pose`` (``.raw``). ``root_position`` (3,), ``root_rotation`` (4,),
    ``joint_rotations`` (13, 4) and ``foot_contact`` (2,) are numpy views onto it (lists
    without numpy); assigning a property writes the struct.
    """

    __slots__ = ("raw",)

    def __init__(self, raw: Optional[N.rc_pose] = None) -> None:
        self.raw: N.rc_pose = raw if raw is not None else N.rc_pose()

    @classmethod
    def bind(cls, height: Optional[float] = None) -> "Pose":
        """The bind pose of a character of this height (default: the default def's height)."""
        if height is None:
            height = N.rc_default_character_def().height
        p = cls()
        N.rc_bind_pose(height, byref(p.raw))
        return p

    def copy(self) -> "Pose":
        """An independent copy."""
        return Pose(self.raw.copy())

    @property
    def root_position(self) -> Any:
        """World position of the pelvis body's origin (m), (3,)."""
        return self.raw.root_position

    @root_position.setter
    def root_position(self, value: Vector) -> None:
        self.raw.root_position = value

    @property
    def root_rotation(self) -> Any:
        """World rotation of the pelvis, quaternion (x, y, z, w)."""
        return self.raw.root_rotation

    @root_rotation.setter
    def root_rotation(self, value: Vector) -> None:
        self.raw.root_rotation = value

    @property
    def joint_rotations(self) -> Any:
        """Per joint (RC_JOINT_*), the child-relative-to-parent rotation (x, y, z, w), (13, 4)."""
        return self.raw.joint_rotations

    @joint_rotations.setter
    def joint_rotations(self, value: Any) -> None:
        self.raw.joint_rotations = value

    @property
    def foot_contact(self) -> Any:
        """RC_CONTACT_* for [LEFT], [RIGHT] (int32)."""
        return self.raw.foot_contact

    @foot_contact.setter
    def foot_contact(self, value: Sequence[int]) -> None:
        self.raw.foot_contact = value

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Pose) and bytes(self.raw) == bytes(other.raw)

    def __repr__(self) -> str:
        return f"Pose(root_position={N._plain(self.raw.root_position)}, root_rotation={N._plain(self.raw.root_rotation)})"


class BodyTransforms:
    """World transforms of the 14 bodies. ``positions`` (14, 3) and ``rotations`` (14, 4) are
    numpy views onto ``raw`` (an ``rc_transform[14]``); lists of lists without numpy."""

    __slots__ = ("raw",)

    def __init__(self, count: int = BODY_COUNT) -> None:
        self.raw = (N.rc_transform * count)()

    def __len__(self) -> int:
        return len(self.raw)

    def __getitem__(self, body: int) -> N.rc_transform:
        return self.raw[body]

    def _flat(self) -> Any:
        return np.frombuffer(self.raw, dtype=np.float32).reshape(len(self.raw), 7)

    @property
    def positions(self) -> Any:
        """Body frame origins (m), (14, 3)."""
        if np is not None:
            return self._flat()[:, 0:3]
        return [list(t.position) for t in self.raw]

    @property
    def rotations(self) -> Any:
        """Body frame rotations (x, y, z, w), (14, 4)."""
        if np is not None:
            return self._flat()[:, 3:7]
        return [list(t.rotation) for t in self.raw]


# ---------------------------------------------------------------------------------------------
# World
# ---------------------------------------------------------------------------------------------


def _destroy_world(handle: N.rc_world_id) -> None:
    if N.rc_world_is_valid(handle):
        N.rc_world_destroy(handle)


def _destroy_character(handle: N.rc_character_id) -> None:
    if N.rc_character_is_valid(handle):
        N.rc_character_destroy(handle)


class World:
    """A world: ground, gravity and the characters in it (rc_world_*).

    ``World(**fields)`` starts from rc_default_world_def() and changes the named fields,
    e.g. ``World(gravity=(0, -9.81, 0), substep=1/600)``. Use it as a context manager, or call
    :meth:`close`; a world not closed is destroyed when garbage-collected. After close, calls
    raise ReactCError(RC_ERR_INVALID_HANDLE) from the library.
    """

    def __init__(self, definition: Optional[N.rc_world_def] = None, **fields: Any) -> None:
        d = definition.copy() if definition is not None else N.rc_default_world_def()
        set_fields(d, fields)
        handle = N.rc_world_id()
        N.rc_world_create(byref(d), byref(handle))
        self._id = handle
        self._characters: "weakref.WeakSet[Character]" = weakref.WeakSet()
        self._finalizer = weakref.finalize(self, _destroy_world, _handle_copy(handle))

    @property
    def id(self) -> N.rc_world_id:
        """The native handle (a copy)."""
        return _handle_copy(self._id)

    @property
    def valid(self) -> bool:
        """True while the world is alive (rc_world_is_valid)."""
        return bool(N.rc_world_is_valid(self._id))

    def step(self, dt: float) -> int:
        """Advances by dt seconds (0 <= dt <= 10) in fixed substeps; returns how many ran.

        Raises ReactCError(RC_ERR_SIMULATION) after stepping if a character went non-finite
        (it was reset; the world remains usable)."""
        n = c_int32(0)
        N.rc_world_step(self._id, dt, byref(n))
        return n.value

    @staticmethod
    def step_all(worlds: Sequence["World"], dt: float) -> None:
        """Steps several worlds by dt in one native call (rc_worlds_step). On failure the
        ReactCError gets ``failed_index``: the index of the world that failed."""
        arr = (N.rc_world_id * len(worlds))(*[w._id for w in worlds])
        failed = c_int32(-1)
        try:
            N.rc_worlds_step(arr, len(worlds), dt, byref(failed))
        except ReactCError as e:
            e.failed_index = failed.value  # type: ignore[attr-defined]
            raise

    @property
    def time(self) -> float:
        """Simulated time (s)."""
        t = c_double(0.0)
        N.rc_world_get_time(self._id, byref(t))
        return t.value

    def set_gravity(self, gravity: Vector) -> None:
        """Sets gravity (m/s^2)."""
        N.rc_world_set_gravity(self._id, _floats(gravity, 3, "gravity"))

    @property
    def character_count(self) -> int:
        """Number of live characters in the world."""
        n = c_int32(0)
        N.rc_world_get_character_count(self._id, byref(n))
        return n.value

    def add_shape(
        self,
        definition: Optional[N.rc_shape_def] = None,
        *,
        heights: Any = None,
        vertices: Any = None,
        indices: Any = None,
        **fields: Any,
    ) -> "Shape":
        """Adds a piece of static or kinematic world geometry (rc_world_add_shape).

        Starts from rc_default_shape_def() (a 1 m box) and changes the named fields, e.g.
        ``world.add_shape(type=rc.SHAPE_SPHERE, radius=0.3, position=(0, 1, 2))``. A heightfield
        takes ``heights`` (a (count_z, count_x) array, or flat with count_x/count_z given); a mesh
        takes ``vertices`` ((n, 3) or flat) and ``indices`` ((m, 3) or flat). The arrays are
        copied by the library."""
        d = definition.copy() if definition is not None else N.rc_default_shape_def()
        set_fields(d, fields)
        keep: List[Any] = []
        if heights is not None:
            rows = heights.tolist() if hasattr(heights, "tolist") else list(heights)
            if rows and isinstance(rows[0], (list, tuple)):
                if "count_z" not in fields:
                    d.count_z = len(rows)
                if "count_x" not in fields:
                    d.count_x = len(rows[0])
                flat = [float(v) for row in rows for v in row]
            else:
                flat = [float(v) for v in rows]
            arr = (c_float * max(1, len(flat)))(*flat)
            if len(flat) < d.count_x * d.count_z:
                raise ValueError(f"heights: {len(flat)} values for a {d.count_x} x {d.count_z} grid")
            keep.append(arr)
            d.heights = ctypes.cast(arr, ctypes.POINTER(c_float))
        if vertices is not None:
            vs = vertices.tolist() if hasattr(vertices, "tolist") else list(vertices)
            flat = [float(v) for row in vs for v in row] if vs and isinstance(vs[0], (list, tuple)) else [float(v) for v in vs]
            if len(flat) % 3:
                raise ValueError(f"vertices: {len(flat)} values is not 3 per vertex")
            arr = (c_float * max(1, len(flat)))(*flat)
            keep.append(arr)
            d.vertices = ctypes.cast(arr, ctypes.POINTER(c_float))
            if "vertex_count" not in fields:
                d.vertex_count = len(flat) // 3
        if indices is not None:
            ix = indices.tolist() if hasattr(indices, "tolist") else list(indices)
            flat_i = [int(v) for row in ix for v in row] if ix and isinstance(ix[0], (list, tuple)) else [int(v) for v in ix]
            arr_i = (c_int32 * max(1, len(flat_i)))(*flat_i)
            keep.append(arr_i)
            d.indices = ctypes.cast(arr_i, ctypes.POINTER(c_int32))
            if "index_count" not in fields:
                d.index_count = len(flat_i)
        handle = N.rc_shape_id()
        N.rc_world_add_shape(self._id, byref(d), byref(handle))
        del keep  # copied by the library
        return Shape(self, handle)

    @property
    def shape_count(self) -> int:
        """Number of shapes in the world (rc_world_get_shape_count)."""
        n = c_int32(0)
        N.rc_world_get_shape_count(self._id, byref(n))
        return n.value

    def raycast(
        self, origin: Vector, direction: Vector, max_distance: float = 1000.0, layer_mask: int = 0xFFFFFFFF
    ) -> Optional[N.rc_ray_hit]:
        """The nearest hit of a ray (rc_world_raycast), or None. ``layer_mask`` selects shapes
        by layer; LAYER_DEFAULT includes the ground plane and LAYER_CHARACTERS the characters'
        bodies (the default mask: everything). The hit has position, normal, distance, shape,
        character and body (-1 unless a character's body)."""
        hit = N.rc_ray_hit()
        found = c_int32(0)
        N.rc_world_raycast(
            self._id,
            _floats(origin, 3, "origin"),
            _floats(direction, 3, "direction"),
            max_distance,
            int(layer_mask) & 0xFFFFFFFF,
            byref(hit),
            byref(found),
        )
        return hit if found.value else None

    def contact_events(self) -> List[N.rc_contact_event]:
        """The contact events of the last step (rc_world_get_contact_events); the world def's
        contact_event_impulse turns them on."""
        n = c_int32(0)
        N.rc_world_get_contact_events(self._id, None, 0, byref(n))
        if n.value == 0:
            return []
        buf = (N.rc_contact_event * n.value)()
        N.rc_world_get_contact_events(self._id, buf, n.value, byref(n))
        return [buf[i].copy() for i in range(n.value)]

    def add_character(self, definition: Optional[N.rc_character_def] = None, **fields: Any) -> "Character":
        """Creates a character (see :class:`Character`)."""
        return Character(self, definition, **fields)

    @property
    def characters(self) -> List["Character"]:
        """The Character objects created through this wrapper that are still open."""
        return [c for c in self._characters if not c.closed]

    @property
    def closed(self) -> bool:
        return not self._finalizer.alive

    def close(self) -> None:
        """Destroys the world and every character in it. Idempotent."""
        for c in list(self._characters):
            c._finalizer.detach()
        if self._finalizer.alive:
            self._finalizer.detach()
            N.rc_world_destroy(self._id)

    def __enter__(self) -> "World":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __repr__(self) -> str:
        state = "closed" if self.closed else f"t={self.time:.4f}s, {self.character_count} characters"
        return f"World({{{self._id.index1}, {self._id.generation}}}, {state})"


# ---------------------------------------------------------------------------------------------
# Shape
# ---------------------------------------------------------------------------------------------


class Shape:
    """A piece of world geometry (rc_shape_*), made by :meth:`World.add_shape`. It lives until
    :meth:`remove` or until its world is closed."""

    __slots__ = ("world", "_id")

    def __init__(self, world: World, handle: N.rc_shape_id) -> None:
        self.world = world
        self._id = handle

    @property
    def id(self) -> N.rc_shape_id:
        """The native handle (a copy)."""
        return _handle_copy(self._id)

    @property
    def valid(self) -> bool:
        """True while the shape is in its (live) world (rc_shape_is_valid)."""
        return bool(N.rc_shape_is_valid(self.world._id, self._id))

    def remove(self) -> None:
        """Removes the shape from its world (rc_world_remove_shape)."""
        N.rc_world_remove_shape(self.world._id, self._id)

    def set_transform(
        self,
        position: Vector,
        rotation: Vector = (0.0, 0.0, 0.0, 1.0),
        linear_velocity: Optional[Vector] = None,
        angular_velocity: Optional[Vector] = None,
    ) -> None:
        """Moves the shape (rc_shape_set_transform); a kinematic shape also takes the velocities
        it moves with through the next step (None: zero; a static shape takes none)."""
        N.rc_shape_set_transform(
            self.world._id,
            self._id,
            _floats(position, 3, "position"),
            _floats(rotation, 4, "rotation"),
            _floats(linear_velocity, 3, "linear_velocity"),
            _floats(angular_velocity, 3, "angular_velocity"),
        )

    @property
    def transform(self) -> N.rc_transform:
        """The shape's position and rotation now (rc_shape_get_transform)."""
        t = N.rc_transform()
        N.rc_shape_get_transform(self.world._id, self._id, byref(t))
        return t

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Shape) and other._id == self._id

    def __hash__(self) -> int:
        return hash(("Shape", self._id.index1, self._id.generation))

    def __repr__(self) -> str:
        return f"Shape({{{self._id.index1}, {self._id.generation}}}, {'valid' if self.valid else 'removed'})"


# ---------------------------------------------------------------------------------------------
# Character
# ---------------------------------------------------------------------------------------------


class PoseBatch:
    """Many poses in one C array, for the batched calls with no Python work per pose.

    ``raw`` is the ``rc_pose`` array; ``root_positions`` (n, 3), ``root_rotations`` (n, 4),
    ``joint_rotations`` (n, 13, 4) and ``foot_contacts`` (n, 2) are numpy views onto it (writing
    to them writes the poses), and ``batch[i]`` is a :class:`Pose` view of one. Needs numpy.
    """

    __slots__ = ("raw", "_rows")

    def __init__(self, count: int, pose: Union["Pose", N.rc_pose, None] = None) -> None:
        if not HAVE_NUMPY:
            raise RuntimeError("PoseBatch needs numpy (REACT_C_NO_NUMPY is set or numpy is missing)")
        if count < 0:
            raise ValueError("count must be >= 0")
        self.raw = (N.rc_pose * count)()
        self._rows = _np_rows(self.raw)
        if pose is not None:
            one = pose.raw if isinstance(pose, Pose) else pose
            for k in range(count):
                self.raw[k] = one

    def __len__(self) -> int:
        return len(self.raw)

    def __getitem__(self, i: int) -> "Pose":
        return Pose(self.raw[i])

    @property
    def root_positions(self) -> Any:
        return self._rows["root_position"]

    @property
    def root_rotations(self) -> Any:
        return self._rows["root_rotation"]

    @property
    def joint_rotations(self) -> Any:
        return self._rows["joint_rotations"]

    @property
    def foot_contacts(self) -> Any:
        return self._rows["foot_contact"]


def _np_rows(raw: Any) -> Any:
    import numpy as np

    return np.ctypeslib.as_array(raw)


class CharacterGroup:
    """A fixed list of characters for the batched calls: one native call sets or reads the poses
    of all of them, into and out of a :class:`PoseBatch` (the ids are built once, here)."""

    __slots__ = ("characters", "_ids")

    def __init__(self, characters: Sequence["Character"]) -> None:
        self.characters = list(characters)
        self._ids = (N.rc_character_id * len(self.characters))(*[c._id for c in self.characters])

    def __len__(self) -> int:
        return len(self.characters)

    def set_target_poses(self, batch: PoseBatch) -> None:
        """batch[i] becomes the target of characters[i] (rc_characters_set_target_poses)."""
        if len(batch) != len(self.characters):
            raise ValueError("the batch and the group differ in length")
        N.rc_characters_set_target_poses(self._ids, batch.raw, len(self.characters))

    def get_poses(self, out: Optional[PoseBatch] = None) -> PoseBatch:
        """The output poses (rc_characters_get_poses), into out (reused) or a new batch."""
        b = out if out is not None else PoseBatch(len(self.characters))
        if len(b) != len(self.characters):
            raise ValueError("the batch and the group differ in length")
        N.rc_characters_get_poses(self._ids, b.raw, len(self.characters))
        return b


class Character:
    """A character standing in a world (rc_character_*).

    ``Character(world, **fields)`` starts from rc_default_character_def() and changes the named
    fields (nested: ``params={"c_v": 0.35}``, ``proportions={"thigh": 0.45}``). Close it (or its
    world) to destroy it; afterwards calls raise ReactCError(RC_ERR_INVALID_HANDLE).
    Bodies are given by index (RC_BODY_*) or by name/alias ("belly", "left_hand", ...).
    """

    def __init__(self, world: World, definition: Optional[N.rc_character_def] = None, **fields: Any) -> None:
        d = definition.copy() if definition is not None else N.rc_default_character_def()
        set_fields(d, fields)
        handle = N.rc_character_id()
        N.rc_character_create(world._id, byref(d), byref(handle))
        self._id = handle
        self._world = world
        self._finalizer = weakref.finalize(self, _destroy_character, _handle_copy(handle))
        world._characters.add(self)

    @property
    def id(self) -> N.rc_character_id:
        """The native handle (a copy)."""
        return _handle_copy(self._id)

    @property
    def world(self) -> World:
        """The World object this character was created in."""
        return self._world

    def world_id(self) -> N.rc_world_id:
        """The native world handle, asked from the library (rc_character_get_world)."""
        out = N.rc_world_id()
        N.rc_character_get_world(self._id, byref(out))
        return out

    @property
    def valid(self) -> bool:
        """True while the character is alive (rc_character_is_valid)."""
        return bool(N.rc_character_is_valid(self._id))

    @property
    def closed(self) -> bool:
        return not self._finalizer.alive

    @property
    def user_data(self) -> int:
        """The def's user_data value."""
        out = c_uint32(0)
        N.rc_character_get_user_data(self._id, byref(out))
        return out.value

    # poses --------------------------------------------------------------------------------

    def set_target_pose(self, pose: Union[Pose, N.rc_pose, None]) -> None:
        """Sets the kinematic (animation) pose to follow (None is passed as NULL)."""
        raw = pose.raw if isinstance(pose, Pose) else pose
        N.rc_character_set_target_pose(self._id, None if raw is None else byref(raw))

    def get_pose(self, out: Optional[Pose] = None) -> Pose:
        """The output pose (the target in KINEMATIC, else the simulated/blended pose).
        Pass ``out`` to fill an existing Pose (its numpy views stay valid)."""
        p = out if out is not None else Pose()
        N.rc_character_get_pose(self._id, byref(p.raw))
        return p

    @property
    def pose(self) -> Pose:
        """The output pose (a new Pose each time)."""
        return self.get_pose()

    @staticmethod
    def set_target_poses(characters: Sequence["Character"], poses: Sequence[Union[Pose, N.rc_pose]]) -> None:
        """Sets poses[i] as the target of characters[i], in one native call."""
        if len(characters) != len(poses):
            raise ValueError("characters and poses differ in length")
        ids = (N.rc_character_id * len(characters))(*[c._id for c in characters])
        raws = (N.rc_pose * len(poses))(*[p.raw if isinstance(p, Pose) else p for p in poses])
        N.rc_characters_set_target_poses(ids, raws, len(characters))

    @staticmethod
    def get_poses(characters: Sequence["Character"]) -> List[Pose]:
        """The output poses of several characters, in one native call."""
        ids = (N.rc_character_id * len(characters))(*[c._id for c in characters])
        raws = (N.rc_pose * len(characters))()
        N.rc_characters_get_poses(ids, raws, len(characters))
        # Each Pose is a view into the one array (which the views keep alive).
        return [Pose(raws[i]) for i in range(len(characters))]

    def body_count(self) -> int:
        """The number of bodies (the size query of rc_character_get_body_transforms)."""
        n = c_int32(0)
        N.rc_character_get_body_transforms(self._id, None, 0, byref(n))
        return n.value

    def body_transforms(self, out: Optional[BodyTransforms] = None) -> BodyTransforms:
        """World transforms of the bodies (collision shapes' frames)."""
        t = out if out is not None else BodyTransforms()
        n = c_int32(0)
        N.rc_character_get_body_transforms(self._id, t.raw, len(t.raw), byref(n))
        return t

    def body_sizes(self) -> Any:
        """Each body's collision shape in its own frame (m), (14, 3): half extents of the boxes
        (pelvis, abdomen, chest, head, feet); (radius, half length, radius) of the capsules along
        y (arms and legs), the half length from the centre to a cap's tip. Either way the half
        extents of the shape's bounding box."""
        buf = ((c_float * 3) * BODY_COUNT)()
        n = c_int32(0)
        N.rc_character_get_body_sizes(self._id, ctypes.cast(buf, ctypes.POINTER(c_float)), BODY_COUNT, byref(n))
        return _view(buf)

    def body_masses(self) -> Any:
        """Each body's mass (kg), (14,)."""
        buf = (c_float * BODY_COUNT)()
        n = c_int32(0)
        N.rc_character_get_body_masses(self._id, buf, BODY_COUNT, byref(n))
        return _view(buf)

    # forces -------------------------------------------------------------------------------

    def apply_force(
        self,
        body: BodyRef,
        force: Vector,
        duration: float,
        point: Optional[Vector] = None,
        space: int = SPACE_WORLD,
    ) -> None:
        """Applies a constant force (N, world frame) to a body for duration seconds of simulated
        time, at point (None: the body's centre of mass) given in space (RC_SPACE_*).
        A KINEMATIC character switches to physics."""
        N.rc_character_apply_force(
            self._id, _resolve_body(body), _floats(force, 3, "force"), _floats(point, 3, "point"), space, duration
        )

    def apply_impulse(
        self, body: BodyRef, impulse: Vector, point: Optional[Vector] = None, space: int = SPACE_WORLD
    ) -> None:
        """Applies an impulse (N*s, world frame) at a point in the next substep."""
        N.rc_character_apply_impulse(
            self._id, _resolve_body(body), _floats(impulse, 3, "impulse"), _floats(point, 3, "point"), space
        )

    def reset(self) -> None:
        """Back to KINEMATIC at the target pose, velocities zero, forces cleared."""
        N.rc_character_reset(self._id)

    @property
    def alignment(self) -> N.rc_transform:
        """The re-alignment of the animation after a recovery (translation, turn about +Y)."""
        t = N.rc_transform()
        N.rc_character_get_alignment(self._id, byref(t))
        return t

    @alignment.setter
    def alignment(self, value: N.rc_transform) -> None:
        N.rc_character_set_alignment(self._id, byref(value))

    def clear_alignment(self) -> None:
        """Identity alignment: the output follows the target pose where the engine puts it."""
        t = N.rc_transform()
        t.rotation[3] = 1.0
        N.rc_character_set_alignment(self._id, byref(t))

    def activate(self, go_limp: bool = False) -> None:
        """Switches to physics now: REACTING, or FALLEN with go_limp. The bodies start with the
        animation's velocities and, reacting, the drives carry its joint rates into the first
        frame (rc_character_activate)."""
        N.rc_character_activate(self._id, 1 if go_limp else 0)

    def get_up(
        self,
        poses: Union[None, PoseBatch, ctypes.Array, Sequence[Union[Pose, N.rc_pose]]] = None,
        frame_time: float = 1 / 60,
    ) -> None:
        """Gets a FALLEN character up (GETTING_UP; rc_character_get_up), best once it is at rest
        (EVENT_AT_REST, ``state_ext.lying``). ``poses`` None: the built-in get-up (onto its front,
        hands and knees, a crouch, standing; about 2.5-3.5 s). Otherwise a get-up animation
        retargeted to this ragdoll, lying at its first pose and standing at its last, frame_time
        seconds apart (2 to 4096 poses, frame_time in [0.001, 1]): a sequence of :class:`Pose` or
        ``rc_pose`` (e.g. ``Motion.poses()``), a :class:`PoseBatch`, or a ctypes ``rc_pose``
        array (frame_time is not used for the built-in get-up). The library aligns the clip to the
        lying body and copies it. Standing still at the end the character is handed back
        (EVENT_RECOVERED, BLENDING, KINEMATIC); EVENT_GET_UP marks the start (value 0 the built-in
        motion, 1 a clip), ``state_ext.get_up_progress`` and ``get_up_force`` follow it.

        Raises ReactCError: RC_ERR_WRONG_STATE unless FALLEN (or frozen, lod 0),
        RC_ERR_INVALID_ARGUMENT for a bad count or frame_time, RC_ERR_NOT_FINITE for a pose
        that is not finite. TypeError for an element that is not a pose."""
        if poses is None:
            N.rc_character_get_up(self._id, None, 0, frame_time)
            return
        if isinstance(poses, PoseBatch):
            raws: Any = poses.raw
        elif isinstance(poses, ctypes.Array) and getattr(poses, "_type_", None) is N.rc_pose:
            raws = poses
        else:
            items = []
            for i, p in enumerate(poses):
                raw = p.raw if isinstance(p, Pose) else p
                if not isinstance(raw, N.rc_pose):
                    raise TypeError(f"poses[{i}]: expected a Pose or rc_pose, got {type(p).__name__}")
                items.append(raw)
            raws = (N.rc_pose * len(items))(*items)
        N.rc_character_get_up(self._id, raws, len(raws), frame_time)

    @property
    def lod(self) -> int:
        """Level of detail: 1 every substep, 2..8 every k-th substep with a k times longer step,
        0 frozen (rc_character_set_lod)."""
        out = c_int32()
        N.rc_character_get_lod(self._id, byref(out))
        return out.value

    @lod.setter
    def lod(self, level: int) -> None:
        N.rc_character_set_lod(self._id, int(level))

    # parameters and state -----------------------------------------------------------------

    def get_params(self) -> N.rc_params:
        """The character's controller parameters (a copy): rc_character_get_params (the whole
        struct)."""
        out = N.rc_params()
        N.rc_character_get_params(self._id, byref(out))
        return out

    def set_params(self, params: Optional[N.rc_params] = None, **fields: Any) -> None:
        """Replaces the parameters: ``params`` (default: the current ones) with fields changed."""
        p = params.copy() if params is not None else self.get_params()
        set_fields(p, fields)
        N.rc_character_set_params(self._id, byref(p))

    params = property(get_params, set_params, doc="The controller parameters (get returns a copy).")

    def get_state(self, out: Optional[N.rc_character_state] = None) -> N.rc_character_state:
        """The reaction state (phase, stepping leg, COM, foot target, contacts, assists, ...)."""
        s = out if out is not None else N.rc_character_state()
        N.rc_character_get_state(self._id, byref(s))
        return s

    @property
    def state(self) -> N.rc_character_state:
        """The reaction state (rc_character_state, the 0.1 fields; see also :attr:`state_ext`)."""
        return self.get_state()

    def get_state_ext(self, out: Optional[N.rc_character_state_ext] = None) -> N.rc_character_state_ext:
        """The state's fields added since 0.1 (absorbing, sway_offset, foot_load,
        helper_momentum, helper_yaw_momentum, pin_friction_ratio, lying, lying_heading,
        get_up_progress, get_up_force, hit_bodies): rc_character_get_state_ext.
        ``out``'s struct_size is set to the full size, so every field is filled."""
        s = out if out is not None else N.rc_character_state_ext()
        s.struct_size = ctypes.sizeof(N.rc_character_state_ext)
        N.rc_character_get_state_ext(self._id, byref(s))
        return s

    @property
    def state_ext(self) -> N.rc_character_state_ext:
        """The state's fields added since 0.1 (an rc_character_state_ext, struct_size set)."""
        return self.get_state_ext()

    @property
    def phase(self) -> Phase:
        """The phase now (a :class:`Phase`, equal to its RC_PHASE_* int)."""
        return self.get_state().phase

    def poll_events(self, capacity: int = 256) -> List[N.rc_event]:
        """Takes the queued events (oldest first, at most capacity) off the queue."""
        if capacity < 0:
            raise ValueError("capacity must be >= 0")
        buf = (N.rc_event * max(capacity, 1))()
        n = c_int32(0)
        N.rc_character_poll_events(self._id, buf if capacity else None, capacity, byref(n))
        return [buf[i].copy() for i in range(n.value)]

    # lifetime -----------------------------------------------------------------------------

    def close(self) -> None:
        """Destroys the character. Idempotent; a no-op once its world is closed."""
        if self._finalizer.alive:
            self._finalizer.detach()
            if N.rc_character_is_valid(self._id):
                N.rc_character_destroy(self._id)

    def __enter__(self) -> "Character":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __repr__(self) -> str:
        if not self.valid:
            return f"Character({{{self._id.index1}, {self._id.generation}}}, closed)"
        return f"Character({{{self._id.index1}, {self._id.generation}}}, {phase_name(self.phase)})"
