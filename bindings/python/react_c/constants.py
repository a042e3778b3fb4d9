"""The ``#define`` values of react_c.h, by their C names without the ``RC_`` prefix
(``RC_BODY_PELVIS`` is ``BODY_PELVIS``). The tests compare every one with the header and the
body/joint ones with the library's name functions."""
from __future__ import annotations

import enum as _enum
from typing import Dict

# version the binding was written against (the library reports its own through version())
VERSION_MAJOR = 0
VERSION_MINOR = 1
VERSION_PATCH = 0
VERSION = (VERSION_MAJOR << 16) | (VERSION_MINOR << 8) | VERSION_PATCH

# result codes
OK = 0
ERR_NULL_ARGUMENT = -1
ERR_INVALID_HANDLE = -2
ERR_INVALID_ARGUMENT = -3
ERR_NOT_FINITE = -4
ERR_BAD_DEF = -5
ERR_OUT_OF_MEMORY = -6
ERR_CAPACITY = -7
ERR_BUFFER_TOO_SMALL = -8
ERR_UNKNOWN_NAME = -9
ERR_SIMULATION = -10
ERR_IO = -11
ERR_PARSE = -12
ERR_UNSUPPORTED = -13
ERR_WRONG_STATE = -14
ERR_INTERNAL = -15

# log levels
LOG_ERROR = 0
LOG_WARNING = 1
LOG_INFO = 2
LOG_DEBUG = 3

MAX_WORLDS = 256
MAX_CHARACTERS = 4096
MAX_MOTIONS = 1024
MAX_SHAPES = 16384

# world geometry
SHAPE_BOX = 0
SHAPE_CAPSULE = 1
SHAPE_SPHERE = 2
SHAPE_PLANE = 3
SHAPE_HEIGHTFIELD = 4
SHAPE_MESH = 5

LAYER_DEFAULT = 0x00000001
LAYER_CHARACTERS = 0x80000000

BODY_COUNT = 14
JOINT_COUNT = 13

BODY_PELVIS = 0
BODY_ABDOMEN = 1
BODY_CHEST = 2
BODY_HEAD = 3
BODY_L_UPPER_ARM = 4
BODY_L_FOREARM = 5
BODY_R_UPPER_ARM = 6
BODY_R_FOREARM = 7
BODY_L_THIGH = 8
BODY_L_SHIN = 9
BODY_L_FOOT = 10
BODY_R_THIGH = 11
BODY_R_SHIN = 12
BODY_R_FOOT = 13

JOINT_WAIST = 0
JOINT_BACK = 1
JOINT_NECK = 2
JOINT_L_SHOULDER = 3
JOINT_L_ELBOW = 4
JOINT_R_SHOULDER = 5
JOINT_R_ELBOW = 6
JOINT_L_HIP = 7
JOINT_L_KNEE = 8
JOINT_L_ANKLE = 9
JOINT_R_HIP = 10
JOINT_R_KNEE = 11
JOINT_R_ANKLE = 12

LEFT = 0
RIGHT = 1

CONTACT_UNKNOWN = -1
CONTACT_OFF = 0
CONTACT_ON = 1

PLACEMENT_PAPER = 0
PLACEMENT_CAPTURE_POINT = 1

PHASE_KINEMATIC = 0
PHASE_REACTING = 1
PHASE_BLENDING = 2
PHASE_FALLEN = 3
PHASE_GETTING_UP = 4

STEP_NONE = 0
STEP_LIFT = 1
STEP_PLACE = 2

SPACE_WORLD = 0
SPACE_LOCAL = 1

EVENT_REACT = 1
EVENT_LIFT = 2
EVENT_PLANT = 3
EVENT_RECOVERED = 4
EVENT_KINEMATIC = 5
EVENT_FELL = 6
EVENT_RESET = 7
EVENT_ABSORBED = 8
EVENT_AT_REST = 9
EVENT_GET_UP = 10
EVENT_HIT = 11

LYING_NONE = 0
LYING_FACE_UP = 1
LYING_FACE_DOWN = 2
LYING_SIDE = 3

# react_c_motion.h
CHANNEL_XPOSITION = 0
CHANNEL_YPOSITION = 1
CHANNEL_ZPOSITION = 2
CHANNEL_XROTATION = 3
CHANNEL_YROTATION = 4
CHANNEL_ZROTATION = 5

LOOP_NONE = 0
LOOP_WRAP = 1
LOOP_ADVANCE = 2

SKELETON_UNKNOWN = 0
SKELETON_CMU = 1
SKELETON_MIXAMO = 2
SKELETON_UNITY = 3
SKELETON_CUSTOM = 4
SKELETON_BIPED = 5
SKELETON_UNREAL = 6
SKELETON_GUESSED = 7

MOTION_SLOT_LEFT_HAND = 14
MOTION_SLOT_RIGHT_HAND = 15
MOTION_SLOT_LEFT_TOE = 16
MOTION_SLOT_RIGHT_TOE = 17
MOTION_SLOT_NECK = 18
MOTION_SLOT_COUNT = 19

MOTION_MAX_JOINTS = 1024
MOTION_MAX_DEPTH = 128
MOTION_MAX_FRAMES = 10000000
MOTION_MAX_VALUES = 268435456
MOTION_MAX_FILE_BYTES = 1073741824
MOTION_MAX_LENGTH = 1.0e6  # m
MOTION_MAX_ANGLE = 1.0e6  # degrees
MOTION_MIN_FRAME_TIME = 1.0e-5  # s
MOTION_MAX_TIME = 1.0e9  # s

#: The library's body names by index (rc_body_name), mirrored for use without a call.
BODY_NAMES = (
    "pelvis",
    "abdomen",
    "chest",
    "head",
    "left_upper_arm",
    "left_forearm",
    "right_upper_arm",
    "right_forearm",
    "left_thigh",
    "left_shin",
    "left_foot",
    "right_thigh",
    "right_shin",
    "right_foot",
)
#: The library's joint names by index (rc_joint_name).
JOINT_NAMES = (
    "waist",
    "back",
    "neck",
    "left_shoulder",
    "left_elbow",
    "right_shoulder",
    "right_elbow",
    "left_hip",
    "left_knee",
    "left_ankle",
    "right_hip",
    "right_knee",
    "right_ankle",
)

class _NamedIntEnum(_enum.IntEnum):
    """An IntEnum that prints as its name ("KINEMATIC") on every Python 3 version, and still
    equals, hashes and formats with a numeric spec (``f"{x:d}"``) like its int."""

    def __str__(self) -> str:
        return self.name

    def __format__(self, spec: str) -> str:
        if spec and spec[-1] in "bcdoxXneEfFgG%":
            return format(int(self), spec)
        return format(self.name, spec)


class Phase(_NamedIntEnum):
    """RC_PHASE_*: ``rc_character_state.phase``."""

    KINEMATIC = PHASE_KINEMATIC
    REACTING = PHASE_REACTING
    BLENDING = PHASE_BLENDING
    FALLEN = PHASE_FALLEN
    GETTING_UP = PHASE_GETTING_UP


class StepPhase(_NamedIntEnum):
    """RC_STEP_*: ``rc_character_state.step_phase``."""

    NONE = STEP_NONE
    LIFT = STEP_LIFT
    PLACE = STEP_PLACE


class Event(_NamedIntEnum):
    """RC_EVENT_*: ``rc_event.type``."""

    REACT = EVENT_REACT
    LIFT = EVENT_LIFT
    PLANT = EVENT_PLANT
    RECOVERED = EVENT_RECOVERED
    KINEMATIC = EVENT_KINEMATIC
    FELL = EVENT_FELL
    RESET = EVENT_RESET
    ABSORBED = EVENT_ABSORBED
    AT_REST = EVENT_AT_REST
    GET_UP = EVENT_GET_UP
    HIT = EVENT_HIT


def _names(prefix: str) -> Dict[int, str]:
    return {v: k[len(prefix):] for k, v in globals().items()
            if k.startswith(prefix) and type(v) is int}


PHASE_NAMES: Dict[int, str] = _names("PHASE_")
STEP_NAMES: Dict[int, str] = _names("STEP_")
EVENT_NAMES: Dict[int, str] = _names("EVENT_")


def phase_name(phase: int) -> str:
    """'KINEMATIC', 'REACTING', 'BLENDING', 'FALLEN', 'GETTING_UP', or '?' (a pure-Python mirror of the
    library's rc_phase_name; ``react_c.phase_name`` asks the library)."""
    return PHASE_NAMES.get(phase, "?")


def step_name(step_phase: int) -> str:
    """'NONE', 'LIFT', 'PLACE', or '?'."""
    return STEP_NAMES.get(step_phase, "?")


def event_name(event_type: int) -> str:
    """'REACT', 'LIFT', 'PLANT', 'RECOVERED', 'KINEMATIC', 'FELL', 'RESET', 'ABSORBED', 'AT_REST',
    'GET_UP', 'HIT', or '?' (a pure-Python mirror of rc_event_name; ``react_c.event_name`` asks
    the library)."""
    return EVENT_NAMES.get(event_type, "?")
