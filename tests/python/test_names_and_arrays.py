"""Phase and event names from the library (rc_phase_name, rc_event_name), the IntEnums, and the
struct array fields that read as numpy arrays (never bare ctypes arrays)."""
import ctypes
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import react_c as rc
from react_c import _native as N


def test_phase_and_event_names_come_from_the_library():
    for value, name in ((0, "KINEMATIC"), (1, "REACTING"), (2, "BLENDING"), (3, "FALLEN"), (4, "GETTING_UP")):
        assert N.rc_phase_name(value) == name.encode()
        assert rc.phase_name(value) == name == rc.Phase(value).name
    events = ["REACT", "LIFT", "PLANT", "RECOVERED", "KINEMATIC", "FELL", "RESET", "ABSORBED", "AT_REST", "GET_UP", "HIT"]
    for value, name in enumerate(events, start=1):
        assert N.rc_event_name(value) == name.encode()
        assert rc.event_name(value) == name == rc.Event(value).name
    # out of range: "" from C, "?" from the binding (as before the C functions existed)
    for bad in (-1, 5, 99, -(2 ** 31), 2 ** 31 - 1):
        assert N.rc_phase_name(bad) == b""
        assert rc.phase_name(bad) == "?"
    for bad in (0, -1, 12, 2 ** 31 - 1):
        assert N.rc_event_name(bad) == b""
        assert rc.event_name(bad) == "?"
    # the pure-Python mirrors in constants agree with the library
    for v in range(-2, 13):
        assert rc.constants.phase_name(v) == rc.phase_name(v)
        assert rc.constants.event_name(v) == rc.event_name(v)


def test_enums_equal_the_header_ints():
    assert [int(p) for p in rc.Phase] == [rc.PHASE_KINEMATIC, rc.PHASE_REACTING, rc.PHASE_BLENDING, rc.PHASE_FALLEN, rc.PHASE_GETTING_UP]
    assert [int(s) for s in rc.StepPhase] == [rc.STEP_NONE, rc.STEP_LIFT, rc.STEP_PLACE]
    assert rc.Event.RECOVERED == rc.EVENT_RECOVERED == 4 and rc.Event.RESET == 7 and rc.Event.ABSORBED == 8 and rc.Event.AT_REST == 9 and rc.Event.GET_UP == 10 and rc.Event.HIT == 11 and len(rc.Event) == 11
    assert rc.Phase.FALLEN == 3 and {3: "x"}[rc.Phase.FALLEN] == "x" and hash(rc.Phase.FALLEN) == hash(3)
    # prints as its name on every Python version; numeric format specs still give the number
    assert str(rc.Phase.KINEMATIC) == "KINEMATIC" and f"{rc.Event.FELL}" == "FELL"
    assert f"{rc.Phase.BLENDING:d}" == "2" and "%d" % rc.Phase.BLENDING == "2" and f"{rc.Phase.FALLEN:>8}" == "  FALLEN"


def _array_fields(cls):
    return [name for name, ctype, *_ in cls._fields_ if issubclass(ctype, ctypes.Array)]


@pytest.mark.parametrize("name", sorted(N.STRUCTS))
def test_every_array_field_reads_as_a_numpy_array(name):
    cls = N.STRUCTS[name]
    s = cls()
    for field in _array_fields(cls):
        value = getattr(s, field)
        assert isinstance(value, np.ndarray), f"{name}.{field} is {type(value).__name__}"
        assert not isinstance(value, ctypes.Array)
        ctype = dict((f, t) for f, t, *_ in cls._fields_)[field]
        assert value.nbytes == ctypes.sizeof(ctype), f"{name}.{field}"
        # a view: writing to it writes the struct's bytes
        before = bytes(s)
        value.flat[0] = 1
        assert bytes(s) != before, f"{name}.{field} is a copy"
        # and the layout is still the C one
        assert getattr(cls, field).offset == rc.struct_offset(name, field) or rc.struct_size(name) == -1
    assert "Array" not in repr(s)


def test_state_pose_and_event_vectors_print_as_numbers(character, world):
    character.apply_force(rc.BODY_ABDOMEN, (0, 0, 600.0), duration=0.1)
    for _ in range(30):
        world.step(1 / 60)
    st = character.state
    assert isinstance(st.phase, rc.Phase) and st.phase == rc.PHASE_REACTING
    assert isinstance(st.step_phase, rc.StepPhase)
    for field in ("com", "com_velocity", "foot_target", "root_offset", "assist_impulse", "foot_contact"):
        v = getattr(st, field)
        assert isinstance(v, np.ndarray), field
        text = str(v)
        assert "c_float" not in text and "c_int" not in text and any(ch.isdigit() for ch in text), (field, text)
    assert st.com.shape == (3,) and st.com.dtype == np.float32 and 0.8 < st.com[1] < 1.1
    assert isinstance(st.assist.head_force, np.ndarray) and st.assist.head_force.shape == (3,)
    pose = character.pose
    assert isinstance(pose.raw.root_position, np.ndarray) and pose.raw.joint_rotations.shape == (rc.JOINT_COUNT, 4)
    events = character.poll_events()
    assert events and events[0].type is rc.Event.REACT
    assert isinstance(events[0].position, np.ndarray) and events[0].position.shape == (3,)
    t = character.alignment
    assert isinstance(t.position, np.ndarray) and isinstance(t.rotation, np.ndarray)


def test_a_view_keeps_its_struct_alive():
    import gc

    with rc.World() as w:
        ch = w.add_character(position=(2.0, 0.0, 0.0))
        com = ch.state.com  # the state struct itself is not kept by the caller
        gc.collect()
        junk = [bytearray(4096) for _ in range(200)]  # reuse freed memory, if any was freed
        assert com[0] == pytest.approx(2.0, abs=0.1)
        del junk


def test_array_fields_take_sequences_and_reject_wrong_shapes():
    t = rc.rc_transform(position=(1, 2, 3), rotation=np.array([0, 0, 0, 1.0]))
    assert t.position.tolist() == [1, 2, 3] and t.rotation[3] == 1
    t.position = [4, 5, 6]
    assert t.position.tolist() == [4, 5, 6]
    with pytest.raises(ValueError):
        t.position = (1, 2)
    p = rc.rc_pose()
    p.joint_rotations = [[0, 0, 0, 1]] * rc.JOINT_COUNT
    assert p.joint_rotations[:, 3].tolist() == [1.0] * rc.JOINT_COUNT
    # a ctypes array of the same type is copied in
    other = rc.rc_transform()
    other.position = N.rc_transform.position.raw(t)
    assert other.position.tolist() == [4, 5, 6]
    # enum fields: set from ints or members; an unknown value reads back as a plain int
    s = rc.rc_character_state()
    s.phase = rc.Phase.FALLEN
    assert s.phase is rc.Phase.FALLEN
    s.phase = 42
    assert s.phase == 42 and type(s.phase) is int
    e = rc.rc_event(type=rc.EVENT_PLANT)
    assert e.type is rc.Event.PLANT


def test_state_fields_are_lists_without_numpy():
    env = dict(os.environ, REACT_C_NO_NUMPY="1")
    code = (
        "import react_c as rc\n"
        "with rc.World() as w:\n"
        "    c = w.add_character()\n"
        "    s = c.state\n"
        "    assert isinstance(s.com, list) and len(s.com) == 3, type(s.com)\n"
        "    assert s.phase is rc.Phase.KINEMATIC\n"
        "    t = rc.rc_transform(position=(1, 2, 3))\n"
        "    assert t.position == [1.0, 2.0, 3.0]\n"
        "print('ok')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         cwd=str(Path(rc.__file__).resolve().parent.parent))
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"
