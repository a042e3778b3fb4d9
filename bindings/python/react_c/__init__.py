"""react_c: physically reactive humanoid characters (balance-recovery stepping) over ODE.

Python binding of the C library libreact_c (ctypes). Quick start::

    import react_c as rc

    with rc.World() as world:
        ch = world.add_character()
        ch.apply_force(rc.BODY_ABDOMEN, (0, 0, 600.0), duration=0.1)   # 60 N*s from behind
        for _ in range(120):
            world.step(1 / 60)
        st = ch.state
        print(st.phase, st.step_count, st.com)    # e.g. "REACTING 2 [0.01 0.95 0.42]"
        if st.phase == rc.Phase.FALLEN: ...       # Phase, StepPhase, Event: IntEnums

Struct array fields (``st.com``, ``st.foot_target``, ``pose.joint_rotations``, ...) are numpy
views onto the C structs.

Conventions (from react_c.h): right-handed, Y up, metres/seconds/kilograms/newtons/radians,
quaternions (x, y, z, w); the built-in character faces +Z, its left is +X.

Layers: :mod:`react_c._native` is the raw ABI (C names, ctypes structs, every function with
argtypes/restype); this package's top level is the Pythonic layer (World, Character, Pose).
The library is looked up as described in :mod:`react_c._loader` (``REACT_C_LIBRARY`` first).
"""
from __future__ import annotations

from . import _native as native
from ._native import (
    STRUCTS,
    rc_assist,
    rc_character_def,
    rc_character_id,
    rc_character_state,
    rc_character_state_ext,
    rc_contact_def,
    rc_event,
    rc_motion_load_def,
    rc_retarget_error,
    rc_motion_id,
    rc_contact_event,
    rc_ray_hit,
    rc_shape_def,
    rc_shape_id,
    rc_params,
    rc_pose,
    rc_proportions,
    rc_transform,
    rc_world_def,
    rc_world_id,
)
from .api import (
    HAVE_NUMPY,
    BodyTransforms,
    Character,
    CharacterGroup,
    Pose,
    PoseBatch,
    Shape,
    World,
    body_from_name,
    body_name,
    body_parent,
    build_info,
    default_character_def,
    default_params,
    default_shape_def,
    default_world_def,
    event_name,
    joint_dof,
    joint_limits,
    joint_name,
    last_error,
    phase_name,
    resolve_proportions,
    result_string,
    set_fields,
    set_log_callback,
    struct_offset,
    struct_size,
    version,
    version_string,
)
from .constants import *  # noqa: F401,F403  (the RC_* defines without the prefix)
from .constants import Event, Phase, StepPhase, step_name
from .errors import ReactCError
from .motion import Motion, default_contact_def, default_motion_load_def, humanoid_skeleton_bvh

#: The path of the loaded native library.
library_path: str = native.library_path

__version__ = "0.1.0"
