"""Getting up (rc_character_get_up, RC_PHASE_GETTING_UP, RC_EVENT_GET_UP, state_ext.get_up_progress
and get_up_force) through Character.get_up: the built-in get-up after a fall, a recorded clip
(a list of Pose, a PoseBatch, a ctypes rc_pose array, Motion.poses()), and the refusals."""
import ctypes
import math

import pytest

import react_c as rc
from react_c import _native as N

DT = 1 / 60


def push_over(world, character, push=2000.0, seconds=8.0):
    """A chest push of push / 10 N*s along +Z (200 N*s by default), stepped until the ragdoll
    says it is at rest (EVENT_AT_REST with a RC_LYING_* value): that event."""
    character.apply_force(rc.BODY_CHEST, (0.0, 0.0, push), 0.1)
    for _ in range(int(seconds / DT)):
        world.step(DT)
        rest = [e for e in character.poll_events() if e.type == rc.EVENT_AT_REST and e.value != rc.LYING_NONE]
        if rest:
            assert character.phase == rc.Phase.FALLEN
            return rest[0]
    raise AssertionError(f"no EVENT_AT_REST within {seconds} s (phase {character.phase})")


def follow_get_up(world, character, seconds=6.0, record=None):
    """Steps until the character is KINEMATIC again (at most seconds): the phases it went
    through (each once, in order), the events, the get_up_progress and get_up_force read every
    frame while GETTING_UP. With record (a list) the output pose of every frame before KINEMATIC
    is appended to it, the lying pose first."""
    phases, events, progress, force = [character.phase], [], [], []
    if record is not None:
        record.append(character.pose)
    for _ in range(int(seconds / DT)):
        world.step(DT)
        phase = character.phase
        if phase != phases[-1]:
            phases.append(phase)
        events += character.poll_events()
        if phase == rc.Phase.GETTING_UP:
            x = character.state_ext
            progress.append(x.get_up_progress)
            force.append(x.get_up_force)
        if phase == rc.Phase.KINEMATIC:
            break
        if record is not None:
            record.append(character.pose)
    return phases, events, progress, force


def raises(code, fn, *args, **kwargs):
    with pytest.raises(rc.ReactCError) as e:
        fn(*args, **kwargs)
    assert e.value.code == code, e.value
    assert e.value.function == "rc_character_get_up" and e.value.message, e.value
    return e.value


def test_names_and_constants():
    assert rc.PHASE_GETTING_UP == 4 and rc.Phase.GETTING_UP == 4 and rc.Phase(4) is rc.Phase.GETTING_UP
    assert rc.EVENT_GET_UP == 10 and rc.Event.GET_UP == 10 and rc.Event(10) is rc.Event.GET_UP
    assert N.rc_phase_name(rc.PHASE_GETTING_UP) == b"GETTING_UP" and rc.phase_name(4) == "GETTING_UP"
    assert N.rc_event_name(rc.EVENT_GET_UP) == b"GET_UP" and rc.event_name(10) == "GET_UP"
    assert rc.constants.phase_name(4) == "GETTING_UP" and rc.constants.event_name(10) == "GET_UP"
    assert str(rc.Phase.GETTING_UP) == "GETTING_UP" and f"{rc.Event.GET_UP}" == "GET_UP"
    # an rc_character_state holding the new phase reads as the enum member
    s = N.rc_character_state()
    s.phase = rc.PHASE_GETTING_UP
    assert s.phase is rc.Phase.GETTING_UP


def test_state_ext_get_up_fields(character):
    # appended after lying_heading: the library's layout and the compiler's, and zero before any
    # get-up (68 bytes: hit_bodies follows them, test_hits.py)
    x = character.state_ext
    assert x.struct_size == ctypes.sizeof(N.rc_character_state_ext) == rc.struct_size("rc_character_state_ext") == 68
    assert N.rc_character_state_ext.get_up_progress.offset == rc.struct_offset("rc_character_state_ext", "get_up_progress") == 56
    assert N.rc_character_state_ext.get_up_force.offset == rc.struct_offset("rc_character_state_ext", "get_up_force") == 60
    assert x.get_up_progress == 0.0 and x.get_up_force == 0.0
    # an older caller's size (56, through lying_heading) is still accepted and leaves them unwritten
    old = N.rc_character_state_ext()
    old.get_up_progress, old.get_up_force = 7.0, 8.0
    old.struct_size = 56
    N.rc_character_get_state_ext(character.id, ctypes.byref(old))
    assert (old.get_up_progress, old.get_up_force) == (7.0, 8.0)


@pytest.mark.parametrize("push", [2000.0, -1500.0], ids=["200_Ns_forward", "150_Ns_backward"])
def test_built_in_get_up_after_a_fall(world, character, push):
    rest = push_over(world, character, push)
    assert rest.value in (rc.LYING_FACE_UP, rc.LYING_FACE_DOWN, rc.LYING_SIDE)
    assert character.state_ext.lying == rest.value
    character.get_up()  # None: the built-in get-up
    assert character.phase == rc.Phase.GETTING_UP
    phases, events, progress, force = follow_get_up(world, character)
    assert phases == [rc.Phase.GETTING_UP, rc.Phase.BLENDING, rc.Phase.KINEMATIC], [str(p) for p in phases]
    types = [e.type for e in events]
    assert rc.Event.FELL not in types
    assert types.count(rc.Event.GET_UP) == 1
    assert types.index(rc.Event.GET_UP) < types.index(rc.Event.RECOVERED) < types.index(rc.Event.KINEMATIC)
    get_up = events[types.index(rc.Event.GET_UP)]
    assert get_up.value == 0  # the built-in motion
    assert get_up.position[1] < 0.5  # the pelvis, on the ground
    # get_up_progress runs from 0 toward 1 while GETTING_UP; the trunk's pull was felt
    assert progress and all(0.0 <= p <= 1.0 for p in progress)
    assert max(progress) > 0.5 and progress[0] < 0.5
    assert max(force) > 0.0 and all(math.isfinite(f) for f in force)
    # handed back standing
    s, x = character.state, character.state_ext
    assert 0.8 < s.com[1] < 1.2, s.com
    assert x.get_up_progress == 0.0 and x.lying == rc.LYING_NONE


def test_get_up_is_refused_unless_fallen(world, character):
    raises(rc.ERR_WRONG_STATE, character.get_up)  # KINEMATIC
    assert character.phase == rc.Phase.KINEMATIC
    character.activate()
    raises(rc.ERR_WRONG_STATE, character.get_up)  # REACTING
    character.reset()
    character.activate(go_limp=True)
    character.get_up()
    assert character.phase == rc.Phase.GETTING_UP
    raises(rc.ERR_WRONG_STATE, character.get_up)  # already getting up
    assert rc.Event.GET_UP in [e.type for e in character.poll_events()]
    # frozen by level of detail 0
    character.reset()
    character.activate(go_limp=True)
    character.lod = 0
    raises(rc.ERR_WRONG_STATE, character.get_up)
    character.lod = 1
    character.get_up()
    assert character.phase == rc.Phase.GETTING_UP
    # a destroyed character
    character.close()
    raises(rc.ERR_INVALID_HANDLE, character.get_up)


def test_get_up_bad_arguments(world, character):
    character.activate(go_limp=True)
    world.step(DT)
    p = character.pose
    bad = p.copy()
    bad.raw.root_position[0] = math.nan
    raises(rc.ERR_INVALID_ARGUMENT, character.get_up, [p])  # count 1
    raises(rc.ERR_INVALID_ARGUMENT, character.get_up, [])  # count 0 with poses: not the built-in one
    raises(rc.ERR_INVALID_ARGUMENT, character.get_up, [p] * 4097)
    raises(rc.ERR_INVALID_ARGUMENT, character.get_up, [p, p], 0.0)
    raises(rc.ERR_INVALID_ARGUMENT, character.get_up, [p, p], math.nan)
    raises(rc.ERR_INVALID_ARGUMENT, character.get_up, [p, p], 0.0009)
    raises(rc.ERR_INVALID_ARGUMENT, character.get_up, [p, p], 1.5)
    e = raises(rc.ERR_NOT_FINITE, character.get_up, [p, bad])
    assert "pose 1 of 2" in e.message, e.message
    # the raw call: NULL poses with a count
    raises(rc.ERR_INVALID_ARGUMENT, N.rc_character_get_up, character.id, None, 3, DT)
    with pytest.raises(TypeError):
        character.get_up([p, "not a pose"])
    # nothing was started by the refusals; the bounds themselves are accepted
    assert character.phase == rc.Phase.FALLEN
    assert rc.Event.GET_UP not in [e.type for e in character.poll_events()]
    character.get_up([p] * 4096, 0.001)
    assert character.phase == rc.Phase.GETTING_UP
    character.reset()
    character.activate(go_limp=True)
    character.get_up((p.raw, p.raw), 1.0)  # rc_pose structs, frame_time at its upper bound
    assert character.phase == rc.Phase.GETTING_UP


def test_a_clip_that_never_stands_falls_again(world, character):
    push_over(world, character)
    lying = character.pose
    character.get_up([lying, lying.copy()], 0.5)
    phases, events, _, _ = follow_get_up(world, character, seconds=4.0)
    assert phases[0] == rc.Phase.GETTING_UP and phases[-1] == rc.Phase.FALLEN, [str(p) for p in phases]
    types = [e.type for e in events]
    assert [e.value for e in events if e.type == rc.Event.GET_UP] == [1]  # a clip
    assert rc.Event.FELL in types and rc.Event.KINEMATIC not in types


@pytest.fixture(scope="module")
def recorded_get_up():
    """The output pose of every frame of a built-in get-up after a 200 N*s forward fall, from the
    lying pose to the last frame before KINEMATIC."""
    record = []
    with rc.World() as w:
        ch = w.add_character()
        push_over(w, ch)
        ch.get_up()
        phases, _, _, _ = follow_get_up(w, ch, record=record)
        assert phases[-1] == rc.Phase.KINEMATIC
    assert 60 < len(record) <= 4096
    assert record[0].raw.root_position[1] < 0.5 < record[-1].raw.root_position[1]  # lying, then standing
    return record


def _as_list(record):
    return record


def _as_pose_batch(record):
    if not rc.HAVE_NUMPY:
        pytest.skip("PoseBatch needs numpy")
    batch = rc.PoseBatch(len(record))
    for i, p in enumerate(record):
        batch.raw[i] = p.raw
    return batch


def _as_ctypes_array(record):
    return (N.rc_pose * len(record))(*[p.raw for p in record])


def _as_motion_poses(record):
    # recorded onto a skeleton and read back retargeted: what rc_motion_get_poses gives a clip
    skeleton = rc.Motion.from_text(rc.humanoid_skeleton_bvh())
    motion = rc.Motion.recording(skeleton, DT)
    for p in record:
        motion.append_pose(p)
    assert motion.frame_count == len(record)
    poses = motion.poses()
    motion.close()
    skeleton.close()
    return poses


@pytest.mark.parametrize("convert", [_as_list, _as_pose_batch, _as_ctypes_array, _as_motion_poses],
                         ids=["list_of_Pose", "PoseBatch", "ctypes_array", "Motion.poses"])
@pytest.mark.parametrize("push", [2000.0, -1500.0], ids=["200_Ns_forward", "150_Ns_backward"])
def test_get_up_from_a_recorded_clip(world, recorded_get_up, convert, push):
    # a second character falls (the same way or the other way) and gets up along the recording
    ch = world.add_character(position=(3.0, 0.0, 0.0))
    push_over(world, ch, push)
    poses = convert(recorded_get_up)
    assert len(poses) == len(recorded_get_up)
    ch.get_up(poses, frame_time=DT)
    assert ch.phase == rc.Phase.GETTING_UP
    phases, events, progress, force = follow_get_up(world, ch, seconds=7.0)
    assert phases == [rc.Phase.GETTING_UP, rc.Phase.BLENDING, rc.Phase.KINEMATIC], [str(p) for p in phases]
    assert [e.value for e in events if e.type == rc.Event.GET_UP] == [1]  # a clip
    assert rc.Event.FELL not in [e.type for e in events]
    assert max(progress) > 0.5 and max(force) > 0.0
    assert 0.8 < ch.state.com[1] < 1.2
