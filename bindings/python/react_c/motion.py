"""Motion clips (react_c_motion.h): BVH load/save, sampling and retargeting onto the ragdoll,
foot contacts, skeleton mapping, and recording simulated poses back to BVH."""
from __future__ import annotations

import os
import weakref
from ctypes import POINTER, byref, c_char_p, c_float, c_int32, cast, create_string_buffer
from typing import Any, List, Optional, Sequence, Tuple, Union

from . import _native as N
from .api import Pose, _decode, _handle_copy, _view, np, set_fields
from .constants import BODY_COUNT, LOOP_NONE

PathLike = Union[str, "os.PathLike[str]"]


def default_contact_def(**fields: Any) -> N.rc_contact_def:
    """rc_default_contact_def(), with the given fields changed."""
    return set_fields(N.rc_default_contact_def(), fields)


def default_motion_load_def(**fields: Any) -> N.rc_motion_load_def:
    """rc_default_motion_load_def(), with the given fields changed (``contact={...}`` nested)."""
    return set_fields(N.rc_default_motion_load_def(), fields)


def _destroy_motion(handle: N.rc_motion_id) -> None:
    if N.rc_motion_is_valid(handle):
        N.rc_motion_destroy(handle)


def _float_buffer(n: int) -> Any:
    return (c_float * max(n, 1))()


def _rows(buf: Any, count: int, width: int) -> Any:
    """count rows of width floats from a flat c_float buffer: an ndarray view or lists."""
    if np is not None:
        return np.ctypeslib.as_array(buf)[: count * width].reshape(count, width)
    flat = list(buf)
    return [flat[i * width : (i + 1) * width] for i in range(count)]


class Motion:
    """A motion clip: a BVH skeleton and its frames (rc_motion_*).

    Create with :meth:`load`, :meth:`from_text` or :meth:`recording`; close it (or use ``with``)
    to destroy it. After close, calls raise ReactCError(RC_ERR_INVALID_HANDLE).
    """

    def __init__(self, handle: N.rc_motion_id) -> None:
        self._id = handle
        self._finalizer = weakref.finalize(self, _destroy_motion, _handle_copy(handle))

    # creation -----------------------------------------------------------------------------

    @staticmethod
    def _load_def(definition: Optional[N.rc_motion_load_def], fields: dict) -> Optional[N.rc_motion_load_def]:
        if definition is None and not fields:
            return None
        d = definition.copy() if definition is not None else N.rc_default_motion_load_def()
        return set_fields(d, fields)

    @classmethod
    def load(cls, path: PathLike, definition: Optional[N.rc_motion_load_def] = None, **fields: Any) -> "Motion":
        """Loads a BVH file; ``fields`` change rc_default_motion_load_def() (scale, first_frame, ...)."""
        d = cls._load_def(definition, fields)
        h = N.rc_motion_id()
        N.rc_motion_load_bvh(os.fsencode(path), None if d is None else byref(d), byref(h))
        return cls(h)

    @classmethod
    def from_text(
        cls, text: Union[str, bytes], definition: Optional[N.rc_motion_load_def] = None, **fields: Any
    ) -> "Motion":
        """Loads BVH text from memory."""
        data = text.encode("utf-8") if isinstance(text, str) else bytes(text)
        d = cls._load_def(definition, fields)
        h = N.rc_motion_id()
        N.rc_motion_load_bvh_memory(data, len(data), None if d is None else byref(d), byref(h))
        return cls(h)

    @classmethod
    def recording(cls, source: "Motion", frame_time: float) -> "Motion":
        """An empty motion on source's skeleton (mapping and target ragdoll too), for recording
        simulated poses with :meth:`append_pose`."""
        h = N.rc_motion_id()
        N.rc_motion_create_recording(source._id, frame_time, byref(h))
        return cls(h)

    # saving and lifetime ------------------------------------------------------------------

    def save(self, path: PathLike, scale: float = 1.0) -> None:
        """Writes BVH text (lengths divided by scale: 1 = metres)."""
        N.rc_motion_save_bvh(self._id, os.fsencode(path), scale)

    def to_text(self, scale: float = 1.0) -> str:
        """The BVH text."""
        n = c_int32(0)
        N.rc_motion_save_bvh_memory(self._id, scale, None, 0, byref(n))
        buf = create_string_buffer(n.value + 1)
        N.rc_motion_save_bvh_memory(self._id, scale, buf, n.value + 1, byref(n))
        return buf.raw[: n.value].decode("utf-8", "replace")

    @property
    def id(self) -> N.rc_motion_id:
        return _handle_copy(self._id)

    @property
    def valid(self) -> bool:
        return bool(N.rc_motion_is_valid(self._id))

    @property
    def closed(self) -> bool:
        return not self._finalizer.alive

    def close(self) -> None:
        """Destroys the motion. Idempotent."""
        if self._finalizer.alive:
            self._finalizer.detach()
            if N.rc_motion_is_valid(self._id):
                N.rc_motion_destroy(self._id)

    def __enter__(self) -> "Motion":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __repr__(self) -> str:
        if not self.valid:
            return "Motion(closed)"
        return f"Motion({self.frame_count} frames, {self.joint_count} joints, {self.duration:.3f} s)"

    # clip information ---------------------------------------------------------------------

    def _int(self, fn: Any, *args: Any) -> int:
        out = c_int32(0)
        fn(self._id, *args, byref(out))
        return out.value

    def _float(self, fn: Any) -> float:
        out = c_float(0)
        fn(self._id, byref(out))
        return out.value

    @property
    def frame_count(self) -> int:
        return self._int(N.rc_motion_get_frame_count)

    @property
    def frame_time(self) -> float:
        """Seconds per frame."""
        return self._float(N.rc_motion_get_frame_time)

    @property
    def duration(self) -> float:
        """frames * frame_time (s)."""
        return self._float(N.rc_motion_get_duration)

    @property
    def joint_count(self) -> int:
        return self._int(N.rc_motion_get_joint_count)

    @property
    def channel_count(self) -> int:
        """Values per frame."""
        return self._int(N.rc_motion_get_channel_count)

    @property
    def has_reference_frame(self) -> bool:
        """True if frame 0 looks like the cgspeed T-pose reference frame of CMU files."""
        return bool(self._int(N.rc_motion_has_reference_frame))

    def drop_frames(self, first: int, count: int) -> None:
        """Removes count frames starting at first."""
        N.rc_motion_drop_frames(self._id, first, count)

    def joint_name(self, joint: int) -> str:
        n = c_int32(0)
        buf = create_string_buffer(256)
        N.rc_motion_get_joint_name(self._id, joint, buf, len(buf), byref(n))
        return _decode(buf.value)

    @property
    def joint_names(self) -> List[str]:
        return [self.joint_name(j) for j in range(self.joint_count)]

    def find_joint(self, name: str) -> int:
        """The joint index for a name (exact, else case-insensitive without "namespace:")."""
        return self._int(N.rc_motion_find_joint, name.encode("utf-8"))

    def joint_parent(self, joint: int) -> int:
        """The parent joint, -1 for the root."""
        return self._int(N.rc_motion_get_joint_parent, joint)

    def joint_offset(self, joint: int) -> List[float]:
        """The joint's OFFSET (m) in its parent's frame."""
        out = (c_float * 3)()
        N.rc_motion_get_joint_offset(self._id, joint, out)
        return list(out)

    def joint_channels(self, joint: int) -> Tuple[List[int], int]:
        """(the RC_CHANNEL_* types in file order, the index of the first value in a frame)."""
        types = (c_int32 * 6)()
        n, first = c_int32(0), c_int32(0)
        N.rc_motion_get_joint_channels(self._id, joint, types, byref(n), byref(first))
        return list(types[: n.value]), first.value

    def frame(self, index: int) -> Any:
        """One frame's raw channel values (metres, degrees)."""
        n = c_int32(0)
        N.rc_motion_get_frame(self._id, index, None, 0, byref(n))
        buf = _float_buffer(n.value)
        N.rc_motion_get_frame(self._id, index, buf, n.value, byref(n))
        return _view(buf)[: n.value] if np is not None else list(buf)[: n.value]

    # sampling -----------------------------------------------------------------------------

    def sample_joints(self, t: float, loop: int = LOOP_NONE) -> Tuple[Any, Any]:
        """Each source joint's local rotation (J, 4) and translation (J, 3) at time t."""
        j = self.joint_count
        rot, trans = _float_buffer(4 * j), _float_buffer(3 * j)
        n = c_int32(0)
        N.rc_motion_sample_joints(self._id, t, loop, rot, trans, j, byref(n))
        return _rows(rot, n.value, 4), _rows(trans, n.value, 3)

    def sample_pose(
        self, t: float, loop: int = LOOP_NONE, out: Optional[Pose] = None, with_error: bool = False
    ) -> Union[Pose, Tuple[Pose, N.rc_retarget_error]]:
        """The motion at time t retargeted to the ragdoll (a Pose for set_target_pose).
        With ``with_error`` also returns the rc_retarget_error."""
        p = out if out is not None else Pose()
        err = N.rc_retarget_error() if with_error else None
        N.rc_motion_sample_pose(self._id, t, loop, byref(p.raw), None if err is None else byref(err))
        return (p, err) if with_error else p

    def poses(self, with_errors: bool = False) -> Union[List[Pose], Tuple[List[Pose], List[N.rc_retarget_error]]]:
        """Every frame retargeted, in one call."""
        n = c_int32(0)
        N.rc_motion_get_poses(self._id, None, None, 0, byref(n))
        raws = (N.rc_pose * max(n.value, 1))()
        errs = (N.rc_retarget_error * max(n.value, 1))() if with_errors else None
        N.rc_motion_get_poses(self._id, raws, errs, n.value, byref(n))
        poses = [Pose(raws[i]) for i in range(n.value)]
        if with_errors:
            return poses, [errs[i] for i in range(n.value)]
        return poses

    # foot contacts ------------------------------------------------------------------------

    def detect_contacts(self, definition: Optional[N.rc_contact_def] = None, **fields: Any) -> None:
        """Recomputes the contact flags (defaults: rc_default_contact_def())."""
        d = None
        if definition is not None or fields:
            d = set_fields(definition.copy() if definition is not None else N.rc_default_contact_def(), fields)
        N.rc_motion_detect_contacts(self._id, None if d is None else byref(d))

    def contacts(self, frame: int) -> List[int]:
        """[left, right] RC_CONTACT_* of a frame."""
        out = (c_int32 * 2)()
        N.rc_motion_get_contacts(self._id, frame, out)
        return list(out)

    def set_contacts(self, frame: int, contact: Sequence[int]) -> None:
        N.rc_motion_set_contacts(self._id, frame, (c_int32 * 2)(*contact))

    # skeleton mapping ---------------------------------------------------------------------

    @property
    def skeleton_convention(self) -> int:
        """RC_SKELETON_*."""
        return self._int(N.rc_motion_get_skeleton_convention)

    def map_body(self, slot: int, joint_name: Optional[str]) -> None:
        """Maps a ragdoll body (RC_BODY_*) or RC_MOTION_SLOT_* to a source joint (None clears)."""
        N.rc_motion_map_body(self._id, slot, None if joint_name is None else joint_name.encode("utf-8"))

    def body_joint(self, slot: int) -> int:
        """The joint a slot maps to, -1 if unmapped."""
        return self._int(N.rc_motion_get_body_joint, slot)

    def is_mapped(self) -> Tuple[bool, str]:
        """(True, "") if sampling poses works, else (False, the library's reason)."""
        out = c_int32(0)
        N.rc_motion_is_mapped(self._id, byref(out))
        reason = "" if out.value else _decode(N.rc_last_error())
        return bool(out.value), reason

    def fit_proportions(self) -> Tuple[N.rc_proportions, float]:
        """Ragdoll proportions fitted to the skeleton, and the height (m) they imply."""
        p = N.rc_proportions()
        h = c_float(0)
        N.rc_motion_fit_proportions(self._id, byref(p), byref(h))
        return p, h.value

    def set_target(self, height: float = 0.0, proportions: Optional[N.rc_proportions] = None) -> None:
        """The ragdoll sampled poses are for (height 0: the fitted one)."""
        N.rc_motion_set_target(self._id, height, None if proportions is None else byref(proportions))

    # back onto the skeleton, and recording ------------------------------------------------

    def pose_to_joints(self, pose: Pose) -> Tuple[Any, List[float]]:
        """A ragdoll pose as each source joint's local rotation (J, 4), and the root translation."""
        j = self.joint_count
        rot = _float_buffer(4 * j)
        root = (c_float * 3)()
        n = c_int32(0)
        N.rc_motion_pose_to_joints(self._id, byref(pose.raw), rot, root, j, byref(n))
        return _rows(rot, n.value, 4), list(root)

    def pose_to_channels(self, pose: Pose) -> Any:
        """A ragdoll pose as one frame of channel values (degrees, metres)."""
        c = self.channel_count
        buf = _float_buffer(c)
        n = c_int32(0)
        N.rc_motion_pose_to_channels(self._id, byref(pose.raw), buf, c, byref(n))
        return _view(buf)[: n.value] if np is not None else list(buf)[: n.value]

    def append_pose(self, pose: Union[Pose, N.rc_pose]) -> None:
        """Appends a ragdoll pose as one frame (with its foot contacts)."""
        raw = pose.raw if isinstance(pose, Pose) else pose
        N.rc_motion_append_pose(self._id, byref(raw))

    def append_frame(self, values: Sequence[float]) -> None:
        """Appends one frame of raw channel values."""
        vals = [float(v) for v in values]
        N.rc_motion_append_frame(self._id, (c_float * max(len(vals), 1))(*vals), len(vals))


# A skeleton named as Unity's Humanoid, built from the ragdoll's own proportions, so a clip-less
# program can still record and save BVH (Motion.recording needs a source skeleton).
def humanoid_skeleton_bvh(proportions: Optional[N.rc_proportions] = None, frame_time: float = 1 / 60) -> str:
    """BVH text of a one-frame bind-pose skeleton (Unity Humanoid names) that matches the
    ragdoll of the given proportions (default: resolve_proportions() of the default def)."""
    from .api import resolve_proportions

    p = proportions if proportions is not None else resolve_proportions()
    lines: List[str] = ["HIERARCHY"]
    counts: List[int] = []

    def joint(kind: str, name: str, offset: Sequence[float], depth: int, rot_only: bool = True) -> None:
        ind = "\t" * depth
        lines.append(f"{ind}{kind} {name}")
        lines.append(f"{ind}{{")
        lines.append(f"{ind}\tOFFSET {offset[0]:.6f} {offset[1]:.6f} {offset[2]:.6f}")
        if rot_only:
            lines.append(f"{ind}\tCHANNELS 3 Zrotation Xrotation Yrotation")
            counts.append(3)
        else:
            lines.append(f"{ind}\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation")
            counts.append(6)

    def end(offset: Sequence[float], depth: int) -> None:
        ind = "\t" * depth
        lines.extend([f"{ind}End Site", f"{ind}{{", f"{ind}\tOFFSET {offset[0]:.6f} {offset[1]:.6f} {offset[2]:.6f}", f"{ind}}}"])

    def close(depth: int) -> None:
        lines.append("\t" * depth + "}")

    joint("ROOT", "Hips", (0.0, 0.0, 0.0), 0, rot_only=False)
    joint("JOINT", "Spine", (0.0, p.pelvis_depth, 0.0), 1)
    joint("JOINT", "Chest", (0.0, p.abdomen, 0.0), 2)
    joint("JOINT", "Neck", (0.0, p.chest, 0.0), 3)
    joint("JOINT", "Head", (0.0, 0.25 * p.neck_head, 0.0), 4)
    end((0.0, 0.75 * p.neck_head, 0.0), 5)
    close(4)
    close(3)
    for side, sx in (("Left", 1.0), ("Right", -1.0)):
        joint("JOINT", f"{side}UpperArm", (sx * 0.5 * p.shoulder_width, p.chest - p.shoulder_drop, 0.0), 3)
        joint("JOINT", f"{side}LowerArm", (0.0, -p.upper_arm, 0.0), 4)
        joint("JOINT", f"{side}Hand", (0.0, -p.forearm * 2.0 / 3.0, 0.0), 5)  # the fitter's wrist
        end((0.0, -p.forearm / 3.0, 0.0), 6)
        close(5)
        close(4)
        close(3)
    close(2)
    close(1)
    for side, sx in (("Left", 1.0), ("Right", -1.0)):
        joint("JOINT", f"{side}UpperLeg", (sx * 0.5 * p.hip_width, 0.0, 0.0), 1)
        joint("JOINT", f"{side}LowerLeg", (0.0, -p.thigh, 0.0), 2)
        joint("JOINT", f"{side}Foot", (0.0, -p.shin, 0.0), 3)
        # the fitter (rc_motion_fit_proportions) takes the toe tip to sit a fifth of the front
        # foot above the sole: place it so, and the fit gives back these proportions
        front = p.foot_length - p.heel
        joint("JOINT", f"{side}Toes", (0.0, -(p.ankle_height - 0.2 * front), 0.75 * front), 4)
        end((0.0, 0.0, 0.25 * front), 5)
        close(4)
        close(3)
        close(2)
        close(1)
    close(0)
    values = [0.0] * sum(counts)
    values[1] = p.pelvis_height  # Hips Yposition: the hip joints' standing height
    lines += ["MOTION", "Frames: 1", f"Frame Time: {frame_time:.7f}", " ".join(f"{v:.6f}" for v in values)]
    return "\n".join(lines) + "\n"
