"""The raw C ABI: ctypes mirrors of every public struct of react_c.h and a prototype
(``argtypes``/``restype``) for every exported function.

Names here are the C names, unchanged. Functions that return a result code raise
:class:`react_c.ReactCError` instead (through ``errcheck``); the others return their value.

Array fields of the structs read as numpy views onto the struct (``state.com`` prints as
numbers and writing to it writes the struct; plain lists without numpy) and take any sequence
of the right shape when assigned. ``rc_character_state.phase`` / ``.step_phase`` and
``rc_event.type`` read as :class:`~react_c.constants.Phase`, :class:`~react_c.constants.StepPhase`
and :class:`~react_c.constants.Event` (IntEnums, equal to the ints; an unknown value stays an
int). ``Struct.field.offset`` and ``.size`` are the C layout, as with plain ctypes.
``lib`` is the loaded ``ctypes.CDLL``; ``BOUND`` is every function name bound (the coverage
test compares it with the library's exports and the header's declarations).
"""
from __future__ import annotations

import ctypes
from ctypes import (
    CFUNCTYPE,
    POINTER,
    Structure,
    c_char_p,
    c_double,
    c_float,
    c_int32,
    c_uint32,
    c_void_p,
)
from typing import Any, Dict, List, Tuple, Type

from . import _arrays, _loader
from .constants import BODY_COUNT, JOINT_COUNT, Event, Phase, StepPhase
from .errors import ReactCError

# ---------------------------------------------------------------------------------------------
# Structs
# ---------------------------------------------------------------------------------------------

_plain = _arrays.plain


class _ArrayField:
    """Stands in for the ctypes descriptor of an array field: reading gives a numpy view onto
    the struct (a list copy without numpy), assigning takes any sequence of the field's shape.
    ``offset`` and ``size`` are the C field's."""

    __slots__ = ("cfield", "offset", "size")

    def __init__(self, cfield: Any) -> None:
        self.cfield = cfield
        self.offset = cfield.offset
        self.size = cfield.size

    def raw(self, obj: Structure) -> ctypes.Array:
        """The ctypes array itself (shares the struct's memory)."""
        return self.cfield.__get__(obj, type(obj))

    def __get__(self, obj: Any, cls: Any = None) -> Any:
        if obj is None:
            return self
        return _arrays.view(self.cfield.__get__(obj, cls))

    def __set__(self, obj: Structure, value: Any) -> None:
        _arrays.assign(self.cfield.__get__(obj, type(obj)), value)


class _EnumField:
    """Stands in for the ctypes descriptor of an int32 field that holds an RC_* enumeration:
    reading gives the IntEnum member (the plain int for a value the enum lacks)."""

    __slots__ = ("cfield", "enum", "offset", "size")

    def __init__(self, cfield: Any, enum_type: Any) -> None:
        self.cfield = cfield
        self.enum = enum_type
        self.offset = cfield.offset
        self.size = cfield.size

    def __get__(self, obj: Any, cls: Any = None) -> Any:
        if obj is None:
            return self
        value = self.cfield.__get__(obj, cls)
        try:
            return self.enum(value)
        except ValueError:
            return value

    def __set__(self, obj: Structure, value: Any) -> None:
        self.cfield.__set__(obj, int(value))


def _wrap_fields(cls: Any, enums: Dict[str, Any]) -> None:
    for name, ctype, *_ in cls._fields_:
        cfield = cls.__dict__.get(name)  # None: inherited (the handles' base), no arrays there
        if cfield is None:
            continue
        if name in enums:
            setattr(cls, name, _EnumField(cfield, enums[name]))
        elif issubclass(ctype, ctypes.Array):
            setattr(cls, name, _ArrayField(cfield))


class _Struct(Structure):
    """Base of the mirrors: readable repr, conversion to plain Python, copies."""

    def to_dict(self) -> Dict[str, Any]:
        """The fields as plain Python values (lists for arrays, dicts for nested structs)."""
        return _plain(self)

    def copy(self):
        """A byte copy of this struct."""
        out = type(self)()
        ctypes.memmove(ctypes.addressof(out), ctypes.addressof(self), ctypes.sizeof(self))
        return out

    def __repr__(self) -> str:
        fields = ", ".join(f"{k}={v!r}" for k, v in self.to_dict().items())
        return f"{type(self).__name__}({fields})"


class _Handle(_Struct):
    _fields_ = [("index1", c_int32), ("generation", c_uint32)]

    def __bool__(self) -> bool:
        return self.index1 != 0

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, type(self))
            and self.index1 == other.index1
            and self.generation == other.generation
        )

    def __hash__(self) -> int:
        return hash((type(self).__name__, self.index1, self.generation))


class rc_world_id(_Handle):
    """A world handle; {0, 0} is null."""


class rc_character_id(_Handle):
    """A character handle; {0, 0} is null."""


class rc_motion_id(_Handle):
    """A motion clip handle; {0, 0} is null."""


Vec3 = c_float * 3
Quat = c_float * 4


class rc_transform(_Struct):
    _fields_ = [("position", Vec3), ("rotation", Quat)]


class rc_pose(_Struct):
    _fields_ = [
        ("root_position", Vec3),
        ("root_rotation", Quat),
        ("joint_rotations", Quat * JOINT_COUNT),
        ("foot_contact", c_int32 * 2),
    ]


class rc_world_def(_Struct):
    _fields_ = [
        ("struct_size", c_uint32),
        ("gravity", Vec3),
        ("ground_enabled", c_int32),
        ("ground_height", c_float),
        ("ground_friction", c_float),
        ("substep", c_float),
        ("max_substeps", c_int32),
        ("solver_iterations", c_int32),
        ("solver_sor", c_float),
        ("erp", c_float),
        ("cfm", c_float),
        ("contact_erp", c_float),
        ("contact_cfm", c_float),
        ("seed", c_uint32),
        ("thread_count", c_int32),
        # appended in 0.2
        ("character_collide_mask", c_uint32),
        ("contact_event_impulse", c_float),
        # appended in 0.3: the engine's job system (rc_enqueue_task_fn, rc_finish_task_fn and
        # their context; NULL: the built-in pool of thread_count - 1 threads)
        ("enqueue_task", c_void_p),
        ("finish_task", c_void_p),
        ("user_task_context", c_void_p),
    ]


class rc_shape_id(_Handle):
    """A shape handle (world geometry); {0, 0} is null."""


class rc_shape_def(_Struct):
    """The pointer fields (heights, vertices, indices) must point at memory that lives until
    rc_world_add_shape returns (the library copies it); the wrapper's World.add_shape keeps it."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("type", c_int32),
        ("position", Vec3),
        ("rotation", Quat),
        ("friction", c_float),
        ("layer", c_uint32),
        ("collide_mask", c_uint32),
        ("kinematic", c_int32),
        ("half_extents", Vec3),
        ("radius", c_float),
        ("half_height", c_float),
        ("normal", Vec3),
        ("offset", c_float),
        ("heights", POINTER(c_float)),
        ("count_x", c_int32),
        ("count_z", c_int32),
        ("cell_size_x", c_float),
        ("cell_size_z", c_float),
        ("vertices", POINTER(c_float)),
        ("indices", POINTER(c_int32)),
        ("vertex_count", c_int32),
        ("index_count", c_int32),
    ]


class rc_ray_hit(_Struct):
    _fields_ = [
        ("position", Vec3),
        ("normal", Vec3),
        ("distance", c_float),
        ("shape", rc_shape_id),
        ("character", rc_character_id),
        ("body", c_int32),
    ]


class rc_contact_event(_Struct):
    _fields_ = [
        ("character", rc_character_id),
        ("body", c_int32),
        ("other_shape", rc_shape_id),
        ("other_character", rc_character_id),
        ("other_body", c_int32),
        ("position", Vec3),
        ("normal", Vec3),
        ("impulse", c_float),
    ]


class rc_proportions(_Struct):
    _fields_ = [
        (name, c_float)
        for name in (
            "pelvis_height",
            "hip_width",
            "thigh",
            "shin",
            "ankle_height",
            "foot_length",
            "foot_width",
            "heel",
            "abdomen",
            "chest",
            "neck_head",
            "shoulder_width",
            "shoulder_drop",
            "upper_arm",
            "forearm",
            "pelvis_depth",
        )
    ]


class rc_params(_Struct):
    _fields_ = [
        ("struct_size", c_uint32),
        ("kp", c_float * JOINT_COUNT),
        ("kv", c_float * JOINT_COUNT),
        ("max_torque", c_float * JOINT_COUNT),
        ("fall_tilt", c_float),
        ("fallen_gain_scale", c_float),
        ("c_f", c_float),
        ("c_v", c_float),
        ("c_d", c_float),
        ("phi_max", c_float),
        ("tau_max", c_float),
        ("lift_time", c_float),
        ("lift_hip", c_float),
        ("lift_knee", c_float),
        ("place_time", c_float),
        ("foot_force_rate", c_float),
        ("foot_force_max", c_float),
        ("head_force_gain", c_float),
        ("head_force_max", c_float),
        ("pin_force_max", c_float),
        ("balanced_speed", c_float),
        ("blend_time", c_float),
        ("max_steps", c_int32),
        ("placement", c_int32),
        ("capture_margin", c_float),
        ("handback_speed", c_float),
        ("step_delay", c_float),
        ("leg_clearance", c_float),
        ("ground_feet", c_int32),
        ("foot_locks", c_int32),
        ("absorb_limit", c_float),
        ("torque_only", c_int32),
        ("protective_arms", c_int32),
        ("upper_body_hits", c_int32),
        ("stance_hip_balance", c_int32),
    ]


class rc_character_def(_Struct):
    _fields_ = [
        ("struct_size", c_uint32),
        ("height", c_float),
        ("mass", c_float),
        ("proportions", rc_proportions),
        ("position", Vec3),
        ("heading", c_float),
        ("foot_friction", c_float),
        ("body_friction", c_float),
        ("self_collision", c_int32),
        ("user_data", c_uint32),
        ("params", rc_params),
    ]


class rc_assist(_Struct):
    _fields_ = [
        ("head_force", Vec3),
        ("foot_force", Vec3),
        ("pin_force", Vec3),
        ("yaw_torque", c_float),
        ("peak_head", c_float),
        ("peak_foot", c_float),
        ("peak_pin", c_float),
        ("peak_yaw", c_float),
    ]


class rc_character_state(_Struct):
    _fields_ = [
        ("phase", c_int32),
        ("step_phase", c_int32),
        ("stepping_leg", c_int32),
        ("step_count", c_int32),
        ("com", Vec3),
        ("com_velocity", Vec3),
        ("foot_target", Vec3),
        ("tilt", c_float),
        ("heading", c_float),
        ("phase_time", c_float),
        ("foot_contact", c_int32 * 2),
        ("ground_contacts", c_uint32),
        ("assist", rc_assist),
        ("root_offset", Vec3),
        ("root_yaw_offset", c_float),
        ("assist_impulse", c_float * 4),
        ("legs_touching", c_int32),
        ("last_step_length", c_float),
    ]

    def __getattr__(self, name: str) -> Any:
        # only reached for a name that is not a field: point the fields added since 0.1 at
        # rc_character_state_ext (rc_character_state keeps its 0.1 layout)
        if name in _STATE_EXT_FIELDS:
            raise AttributeError(
                f"rc_character_state has no field {name!r}: it is in rc_character_state_ext "
                f"(Character.state_ext, rc_character_get_state_ext)"
            )
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")


class rc_character_state_ext(_Struct):
    """The state's fields added since 0.1. ``struct_size`` is set by the caller (the
    constructor sets it to ``sizeof``); rc_character_get_state_ext writes that many bytes."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("absorbing", c_int32),
        ("sway_offset", c_float * 3),
        ("foot_load", c_float * 2),
        ("helper_momentum", Vec3),
        ("helper_yaw_momentum", c_float),
        ("pin_friction_ratio", c_float),
        ("lying", c_int32),
        ("lying_heading", c_float),
        ("get_up_progress", c_float),
        ("get_up_force", c_float),
        ("hit_bodies", c_uint32),
    ]

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        if not args and "struct_size" not in kwargs:
            self.struct_size = ctypes.sizeof(type(self))


_STATE_EXT_FIELDS = frozenset(f for f, *_ in rc_character_state_ext._fields_) - {"struct_size"}


class rc_event(_Struct):
    _fields_ = [
        ("type", c_int32),
        ("value", c_int32),
        ("time", c_double),
        ("position", Vec3),
        ("pad_", c_float),
    ]


# react_c_motion.h ------------------------------------------------------------------------------


class rc_contact_def(_Struct):
    _fields_ = [
        ("struct_size", c_uint32),
        ("height_on", c_float),
        ("height_off", c_float),
        ("speed_on", c_float),
        ("speed_off", c_float),
        ("min_frames", c_int32),
    ]


class rc_motion_load_def(_Struct):
    _fields_ = [
        ("struct_size", c_uint32),
        ("scale", c_float),
        ("first_frame", c_int32),
        ("contact", rc_contact_def),
    ]


class rc_retarget_error(_Struct):
    _fields_ = [
        ("joint_error", c_float * JOINT_COUNT),
        ("mean_error", c_float),
        ("max_error", c_float),
        ("worst_joint", c_int32),
    ]


_ENUM_FIELDS: Dict[str, Dict[str, Any]] = {
    "rc_character_state": {"phase": Phase, "step_phase": StepPhase},
    "rc_event": {"type": Event},
}

#: Every public struct by its C name (the layout tests walk this).
STRUCTS: Dict[str, Type[Structure]] = {
    cls.__name__: cls
    for cls in (
        rc_world_id,
        rc_character_id,
        rc_motion_id,
        rc_transform,
        rc_pose,
        rc_world_def,
        rc_shape_id,
        rc_shape_def,
        rc_ray_hit,
        rc_contact_event,
        rc_proportions,
        rc_params,
        rc_character_def,
        rc_assist,
        rc_character_state,
        rc_character_state_ext,
        rc_event,
        rc_contact_def,
        rc_motion_load_def,
        rc_retarget_error,
    )
}

for _cls in STRUCTS.values():
    _wrap_fields(_cls, _ENUM_FIELDS.get(_cls.__name__, {}))
del _cls

#: typedef void (*rc_log_fn)(int32_t level, const char* message, void* user_data);
rc_log_fn = CFUNCTYPE(None, c_int32, c_char_p, c_void_p)

# ---------------------------------------------------------------------------------------------
# Functions
# ---------------------------------------------------------------------------------------------

lib, library_path = _loader.load_library()


def _last_error() -> str:
    raw = lib.rc_last_error()
    return raw.decode("utf-8", "replace") if raw else ""


def _result_name(code: int) -> str:
    raw = lib.rc_result_string(code)
    return raw.decode("ascii", "replace") if raw else "RC_ERR_UNKNOWN_RESULT"


def _check(result: int, func: Any, args: Tuple[Any, ...]) -> int:
    # Read the thread's last error right away: the next library call replaces it.
    if result < 0:
        raise ReactCError(result, _result_name(result), _last_error(), func.__name__)
    return result


P = POINTER
RESULT = "result"  # returns an int32_t result code: checked, raises ReactCError
VALUE = "value"  # returns a value: passed through

# name: (kind, restype, argtypes). Keep in header order.
_PROTOTYPES: Dict[str, Tuple[str, Any, List[Any]]] = {
    # version and build
    "rc_version": (VALUE, c_uint32, []),
    "rc_version_string": (VALUE, c_char_p, []),
    "rc_build_info": (VALUE, c_char_p, []),
    # results, errors, logging
    "rc_result_string": (VALUE, c_char_p, [c_int32]),
    "rc_last_error": (VALUE, c_char_p, []),
    "rc_set_log_callback": (RESULT, c_int32, [rc_log_fn, c_void_p, c_int32]),
    # the built-in humanoid
    "rc_body_parent": (VALUE, c_int32, [c_int32]),
    "rc_body_name": (VALUE, c_char_p, [c_int32]),
    "rc_joint_name": (VALUE, c_char_p, [c_int32]),
    "rc_body_from_name": (RESULT, c_int32, [c_char_p, P(c_int32)]),
    "rc_joint_dof": (VALUE, c_int32, [c_int32]),
    "rc_joint_limits": (RESULT, c_int32, [c_int32, P(c_float)]),
    "rc_phase_name": (VALUE, c_char_p, [c_int32]),
    "rc_event_name": (VALUE, c_char_p, [c_int32]),
    # poses
    "rc_bind_pose": (RESULT, c_int32, [c_float, P(rc_pose)]),
    # world
    "rc_default_world_def": (VALUE, rc_world_def, []),
    "rc_world_create": (RESULT, c_int32, [P(rc_world_def), P(rc_world_id)]),
    "rc_world_destroy": (RESULT, c_int32, [rc_world_id]),
    "rc_world_is_valid": (VALUE, c_int32, [rc_world_id]),
    "rc_world_step": (RESULT, c_int32, [rc_world_id, c_float, P(c_int32)]),
    "rc_world_get_time": (RESULT, c_int32, [rc_world_id, P(c_double)]),
    "rc_world_set_gravity": (RESULT, c_int32, [rc_world_id, P(c_float)]),
    "rc_world_get_character_count": (RESULT, c_int32, [rc_world_id, P(c_int32)]),
    "rc_worlds_step": (RESULT, c_int32, [P(rc_world_id), c_int32, c_float, P(c_int32)]),
    # world geometry
    "rc_default_shape_def": (VALUE, rc_shape_def, []),
    "rc_world_add_shape": (RESULT, c_int32, [rc_world_id, P(rc_shape_def), P(rc_shape_id)]),
    "rc_world_remove_shape": (RESULT, c_int32, [rc_world_id, rc_shape_id]),
    "rc_shape_is_valid": (VALUE, c_int32, [rc_world_id, rc_shape_id]),
    "rc_world_get_shape_count": (RESULT, c_int32, [rc_world_id, P(c_int32)]),
    "rc_shape_set_transform": (
        RESULT,
        c_int32,
        [rc_world_id, rc_shape_id, P(c_float), P(c_float), P(c_float), P(c_float)],
    ),
    "rc_shape_get_transform": (RESULT, c_int32, [rc_world_id, rc_shape_id, P(rc_transform)]),
    "rc_world_raycast": (
        RESULT,
        c_int32,
        [rc_world_id, P(c_float), P(c_float), c_float, c_uint32, P(rc_ray_hit), P(c_int32)],
    ),
    "rc_world_get_contact_events": (RESULT, c_int32, [rc_world_id, P(rc_contact_event), c_int32, P(c_int32)]),
    # character definition and parameters
    "rc_default_params": (VALUE, rc_params, []),
    "rc_default_character_def": (VALUE, rc_character_def, []),
    "rc_resolve_proportions": (RESULT, c_int32, [P(rc_character_def), P(rc_proportions)]),
    # character
    "rc_character_create": (RESULT, c_int32, [rc_world_id, P(rc_character_def), P(rc_character_id)]),
    "rc_character_destroy": (RESULT, c_int32, [rc_character_id]),
    "rc_character_is_valid": (VALUE, c_int32, [rc_character_id]),
    "rc_character_get_world": (RESULT, c_int32, [rc_character_id, P(rc_world_id)]),
    "rc_character_get_user_data": (RESULT, c_int32, [rc_character_id, P(c_uint32)]),
    "rc_character_set_target_pose": (RESULT, c_int32, [rc_character_id, P(rc_pose)]),
    "rc_characters_set_target_poses": (RESULT, c_int32, [P(rc_character_id), P(rc_pose), c_int32]),
    "rc_character_get_pose": (RESULT, c_int32, [rc_character_id, P(rc_pose)]),
    "rc_characters_get_poses": (RESULT, c_int32, [P(rc_character_id), P(rc_pose), c_int32]),
    "rc_character_get_body_transforms": (
        RESULT,
        c_int32,
        [rc_character_id, P(rc_transform), c_int32, P(c_int32)],
    ),
    "rc_character_get_body_sizes": (RESULT, c_int32, [rc_character_id, P(c_float), c_int32, P(c_int32)]),
    "rc_character_get_body_masses": (RESULT, c_int32, [rc_character_id, P(c_float), c_int32, P(c_int32)]),
    "rc_character_apply_force": (
        RESULT,
        c_int32,
        [rc_character_id, c_int32, P(c_float), P(c_float), c_int32, c_float],
    ),
    "rc_character_apply_impulse": (RESULT, c_int32, [rc_character_id, c_int32, P(c_float), P(c_float), c_int32]),
    "rc_character_reset": (RESULT, c_int32, [rc_character_id]),
    "rc_character_activate": (RESULT, c_int32, [rc_character_id, c_int32]),
    "rc_character_get_up": (RESULT, c_int32, [rc_character_id, P(rc_pose), c_int32, c_float]),
    "rc_character_set_lod": (RESULT, c_int32, [rc_character_id, c_int32]),
    "rc_character_get_lod": (RESULT, c_int32, [rc_character_id, POINTER(c_int32)]),
    "rc_character_get_alignment": (RESULT, c_int32, [rc_character_id, P(rc_transform)]),
    "rc_character_set_alignment": (RESULT, c_int32, [rc_character_id, P(rc_transform)]),
    "rc_character_get_params": (RESULT, c_int32, [rc_character_id, P(rc_params)]),
    "rc_character_set_params": (RESULT, c_int32, [rc_character_id, P(rc_params)]),
    "rc_character_get_state": (RESULT, c_int32, [rc_character_id, P(rc_character_state)]),
    "rc_character_get_state_ext": (RESULT, c_int32, [rc_character_id, P(rc_character_state_ext)]),
    "rc_character_poll_events": (RESULT, c_int32, [rc_character_id, P(rc_event), c_int32, P(c_int32)]),
    # ABI layout
    "rc_struct_size": (VALUE, c_int32, [c_char_p]),
    "rc_struct_offset": (VALUE, c_int32, [c_char_p, c_char_p]),
    # react_c_motion.h: loading, saving, lifetime
    "rc_default_contact_def": (VALUE, rc_contact_def, []),
    "rc_default_motion_load_def": (VALUE, rc_motion_load_def, []),
    "rc_motion_load_bvh": (RESULT, c_int32, [c_char_p, P(rc_motion_load_def), P(rc_motion_id)]),
    "rc_motion_load_bvh_memory": (RESULT, c_int32, [c_char_p, c_int32, P(rc_motion_load_def), P(rc_motion_id)]),
    "rc_motion_save_bvh": (RESULT, c_int32, [rc_motion_id, c_char_p, c_float]),
    "rc_motion_save_bvh_memory": (RESULT, c_int32, [rc_motion_id, c_float, c_char_p, c_int32, P(c_int32)]),
    "rc_motion_destroy": (RESULT, c_int32, [rc_motion_id]),
    "rc_motion_is_valid": (VALUE, c_int32, [rc_motion_id]),
    # clip information and raw data
    "rc_motion_get_frame_count": (RESULT, c_int32, [rc_motion_id, P(c_int32)]),
    "rc_motion_get_frame_time": (RESULT, c_int32, [rc_motion_id, P(c_float)]),
    "rc_motion_get_duration": (RESULT, c_int32, [rc_motion_id, P(c_float)]),
    "rc_motion_get_joint_count": (RESULT, c_int32, [rc_motion_id, P(c_int32)]),
    "rc_motion_get_channel_count": (RESULT, c_int32, [rc_motion_id, P(c_int32)]),
    "rc_motion_has_reference_frame": (RESULT, c_int32, [rc_motion_id, P(c_int32)]),
    "rc_motion_drop_frames": (RESULT, c_int32, [rc_motion_id, c_int32, c_int32]),
    "rc_motion_get_joint_name": (RESULT, c_int32, [rc_motion_id, c_int32, c_char_p, c_int32, P(c_int32)]),
    "rc_motion_find_joint": (RESULT, c_int32, [rc_motion_id, c_char_p, P(c_int32)]),
    "rc_motion_get_joint_parent": (RESULT, c_int32, [rc_motion_id, c_int32, P(c_int32)]),
    "rc_motion_get_joint_offset": (RESULT, c_int32, [rc_motion_id, c_int32, P(c_float)]),
    "rc_motion_get_joint_channels": (RESULT, c_int32, [rc_motion_id, c_int32, P(c_int32), P(c_int32), P(c_int32)]),
    "rc_motion_get_frame": (RESULT, c_int32, [rc_motion_id, c_int32, P(c_float), c_int32, P(c_int32)]),
    # sampling
    "rc_motion_sample_joints": (
        RESULT,
        c_int32,
        [rc_motion_id, c_double, c_int32, P(c_float), P(c_float), c_int32, P(c_int32)],
    ),
    "rc_motion_sample_pose": (RESULT, c_int32, [rc_motion_id, c_double, c_int32, P(rc_pose), P(rc_retarget_error)]),
    "rc_motion_get_poses": (RESULT, c_int32, [rc_motion_id, P(rc_pose), P(rc_retarget_error), c_int32, P(c_int32)]),
    # foot contacts
    "rc_motion_detect_contacts": (RESULT, c_int32, [rc_motion_id, P(rc_contact_def)]),
    "rc_motion_get_contacts": (RESULT, c_int32, [rc_motion_id, c_int32, P(c_int32)]),
    "rc_motion_set_contacts": (RESULT, c_int32, [rc_motion_id, c_int32, P(c_int32)]),
    # skeleton mapping and the fitted ragdoll
    "rc_motion_get_skeleton_convention": (RESULT, c_int32, [rc_motion_id, P(c_int32)]),
    "rc_motion_map_body": (RESULT, c_int32, [rc_motion_id, c_int32, c_char_p]),
    "rc_motion_get_body_joint": (RESULT, c_int32, [rc_motion_id, c_int32, P(c_int32)]),
    "rc_motion_is_mapped": (RESULT, c_int32, [rc_motion_id, P(c_int32)]),
    "rc_motion_fit_proportions": (RESULT, c_int32, [rc_motion_id, P(rc_proportions), P(c_float)]),
    "rc_motion_set_target": (RESULT, c_int32, [rc_motion_id, c_float, P(rc_proportions)]),
    # ragdoll poses back onto the source skeleton, and recording
    "rc_motion_pose_to_joints": (
        RESULT,
        c_int32,
        [rc_motion_id, P(rc_pose), P(c_float), P(c_float), c_int32, P(c_int32)],
    ),
    "rc_motion_pose_to_channels": (RESULT, c_int32, [rc_motion_id, P(rc_pose), P(c_float), c_int32, P(c_int32)]),
    "rc_motion_create_recording": (RESULT, c_int32, [rc_motion_id, c_float, P(rc_motion_id)]),
    "rc_motion_append_pose": (RESULT, c_int32, [rc_motion_id, P(rc_pose)]),
    "rc_motion_append_frame": (RESULT, c_int32, [rc_motion_id, P(c_float), c_int32]),
}

#: Names of the functions this binding declares and the library exports.
BOUND: List[str] = []
#: Names declared here that the loaded library does not export (an older library).
MISSING: List[str] = []

for _name, (_kind, _restype, _argtypes) in _PROTOTYPES.items():
    try:
        _f = getattr(lib, _name)
    except AttributeError:
        MISSING.append(_name)
        continue
    _f.restype = _restype
    _f.argtypes = _argtypes
    if _kind == RESULT:
        _f.errcheck = _check
    globals()[_name] = _f
    BOUND.append(_name)

#: Every name declared in this module's prototype table.
DECLARED: List[str] = list(_PROTOTYPES)

del _name, _kind, _restype, _argtypes

assert BODY_COUNT == 14
