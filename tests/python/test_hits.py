"""Upper-body hits (rc_params.upper_body_hits, RC_EVENT_HIT, state_ext.hit_bodies): the CMU walk
(35_01) hit at the head from the front with a push its gait absorbs goes on walking (KINEMATIC)
while the upper body takes the push physically; upper_body_hits 0 turns it off, 2 is refused;
get_params fills the binding's whole rc_params (struct_size set to its sizeof)."""
import ctypes
import math

import numpy as np
import pytest

import react_c as rc
from react_c import _native as N

from conftest import REPO

DT = 1 / 60
CMU_WALK = REPO / "data" / "mocap" / "cmu" / "35_01.bvh"
CMU_SCALE = 0.056444


@pytest.fixture(scope="module")
def walk():
    m = rc.Motion.load(CMU_WALK, scale=CMU_SCALE, first_frame=1)
    m.set_target(1.75)
    yield m
    m.close()


def quat_angle_deg(a, b):
    d = abs(float(np.dot(np.asarray(a, dtype=float), np.asarray(b, dtype=float))))
    return math.degrees(2.0 * math.acos(min(1.0, d)))


def walk_and_hit(walk, upper_body_hits=None, impulse=20.0, after=2.0):
    """A default character driven by the walk every frame for 1 s, then an impulse (N*s) at the
    head from the front (against its heading), then `after` s more of the walk. Returns the
    events after the push (with the frame they were polled in), hit_bodies and the phase of every
    frame after it, and the neck's angle from the clip's neck each frame (degrees)."""
    with rc.World() as w:
        ch = w.add_character()
        if upper_body_hits is not None:
            p = ch.params
            p.upper_body_hits = upper_body_hits
            ch.params = p
            assert ch.params.upper_body_hits == upper_body_hits
        t = 0.0
        for _ in range(60):
            ch.set_target_pose(walk.sample_pose(t + DT, rc.LOOP_ADVANCE))
            w.step(DT)
            t += DT
        assert ch.phase == rc.Phase.KINEMATIC
        ch.poll_events()
        h = ch.state.heading
        ch.apply_impulse(rc.BODY_HEAD, (-impulse * math.sin(h), 0.0, -impulse * math.cos(h)))
        events, bodies, phases, neck = [], [], [], []
        for frame in range(int(round(after / DT))):
            clip = walk.sample_pose(t + DT, rc.LOOP_ADVANCE)
            ch.set_target_pose(clip)
            w.step(DT)
            t += DT
            events += [(frame, e) for e in ch.poll_events()]
            bodies.append(ch.state_ext.hit_bodies)
            phases.append(ch.phase)
            neck.append(quat_angle_deg(ch.pose.raw.joint_rotations[rc.JOINT_NECK], clip.raw.joint_rotations[rc.JOINT_NECK]))
        return events, bodies, phases, neck


def test_hit_event_name_and_enum():
    assert rc.EVENT_HIT == rc.Event.HIT == 11
    assert N.rc_event_name(rc.EVENT_HIT) == b"HIT"
    assert rc.event_name(11) == rc.constants.event_name(11) == "HIT" == str(rc.Event.HIT)
    assert rc.Event(11) is rc.Event.HIT


def test_params_and_state_ext_fields():
    assert N.rc_default_params().upper_body_hits == 1
    assert rc.default_character_def().params.upper_body_hits == 1
    ext = N.rc_character_state_ext
    assert ctypes.sizeof(ext) == 68
    assert ext.hit_bodies.offset == 64 == rc.struct_offset("rc_character_state_ext", "hit_bodies")
    # an older caller's size (64, through get_up_force) is still accepted and leaves it unwritten
    with rc.World() as w:
        ch = w.add_character()
        old = N.rc_character_state_ext(struct_size=64, hit_bodies=0x1234)
        N.rc_character_get_state_ext(ch.id, ctypes.byref(old))
        assert old.struct_size == 64 and old.hit_bodies == 0x1234
        assert ch.state_ext.hit_bodies == 0
    assert N.rc_params.upper_body_hits.offset == rc.struct_offset("rc_params", "upper_body_hits")
    assert N.rc_params.upper_body_hits.offset == ctypes.sizeof(N.rc_params) - 8  # appended (stance_hip_balance after it)


def test_get_params_fills_the_whole_struct(character):
    p = character.get_params()
    assert p.struct_size == ctypes.sizeof(N.rc_params) == rc.struct_size("rc_params")
    assert p.upper_body_hits == 1 and character.params.upper_body_hits == 1
    # whatever struct_size the caller's struct holds (an uninitialised one: any value), the whole
    # struct is written
    for garbage in (0, N.rc_params.upper_body_hits.offset, 12345):
        raw = N.rc_params(struct_size=garbage, upper_body_hits=7)
        N.rc_character_get_params(character.id, ctypes.byref(raw))
        assert raw.struct_size == ctypes.sizeof(N.rc_params) and raw.upper_body_hits == 1
        assert raw.protective_arms == 1 and raw.max_steps == p.max_steps


def test_upper_body_hits_2_is_refused(world, character):
    before = character.get_params()
    with pytest.raises(rc.ReactCError) as e:
        character.set_params(upper_body_hits=2)
    assert e.value.code == rc.ERR_INVALID_ARGUMENT, e.value
    assert e.value.function == "rc_character_set_params" and "upper_body_hits" in e.value.message, e.value
    assert bytes(character.get_params()) == bytes(before) and character.params.upper_body_hits == 1
    p = character.params
    p.upper_body_hits = -1
    with pytest.raises(rc.ReactCError) as e:
        character.params = p
    assert e.value.code == rc.ERR_INVALID_ARGUMENT, e.value
    # a def with it is refused too, and makes no character
    d = rc.default_character_def()
    d.params.upper_body_hits = 2
    with pytest.raises(rc.ReactCError) as e:
        world.add_character(d)
    assert e.value.code == rc.ERR_INVALID_ARGUMENT, e.value
    assert world.character_count == 1


def test_a_head_hit_on_the_walk(walk):
    events, bodies, phases, neck = walk_and_hit(walk)
    hits = [(f, e) for f, e in events if e.type == rc.Event.HIT]
    assert len(hits) == 1, events
    frame, hit = hits[0]
    assert frame <= 2 and hit.value == rc.BODY_HEAD, (frame, hit.value)
    assert 1.2 < hit.position[1] < 2.0, hit.position  # at the head
    # the upper body is simulated (abdomen, chest, head, arms) within a few frames
    assert 0xFE in bodies[:5], [hex(b) for b in bodies[:5]]
    # the walk goes on: KINEMATIC for the next 2 s, no reaction or fall
    assert all(p == rc.Phase.KINEMATIC for p in phases), set(phases)
    assert not [e for _, e in events if e.type in (rc.Event.REACT, rc.Event.FELL)]
    # the head is pushed back: the neck turns away from the clip's by 10 degrees within 0.6 s
    assert max(neck[:36]) >= 10.0, max(neck[:36])
    # over by the end: nothing simulated, the neck the clip's again
    assert bodies[-1] == 0 and neck[-1] < 1.0, (hex(bodies[-1]), neck[-1])


def test_no_hit_with_upper_body_hits_0(walk):
    events, bodies, phases, neck = walk_and_hit(walk, upper_body_hits=0)
    assert not [e for _, e in events if e.type == rc.Event.HIT], events
    assert all(b == 0 for b in bodies), {hex(b) for b in bodies}
    assert all(p == rc.Phase.KINEMATIC for p in phases), set(phases)  # absorbed by the gait's sway
