"""What a game sees: pushes switch a standing character to physics, a hard push ends in a fall,
and KINEMATIC output is the animation input unchanged."""
import math
import os
import random
import subprocess
import sys
from pathlib import Path

import pytest

import react_c as rc

DT = 1 / 60


def run(world, seconds):
    for _ in range(int(round(seconds / DT))):
        world.step(DT)


def test_a_push_on_a_standing_character_starts_reacting(world, character):
    run(world, 0.2)
    assert character.phase == rc.PHASE_KINEMATIC
    character.apply_force(rc.BODY_ABDOMEN, (0, 0, 300.0), 0.1)  # 30 N*s from behind
    world.step(DT)
    s = character.state
    assert s.phase == rc.PHASE_REACTING
    run(world, 0.1)
    assert character.state.com_velocity[2] > 0.05  # it moves the way it was pushed
    events = character.poll_events()
    assert events and events[0].type == rc.EVENT_REACT
    assert events[0].time == pytest.approx(0.2 + DT, abs=2 * DT)


def test_a_200_Ns_push_ends_fallen(world, character):
    character.apply_force("belly", (0, 0, 2000.0), 0.1)  # 200 N*s
    fell_at = None
    for frame in range(int(3.0 / DT)):
        world.step(DT)
        if fell_at is None and character.phase == rc.PHASE_FALLEN:
            fell_at = frame * DT
    s = character.state
    assert s.phase == rc.PHASE_FALLEN, rc.phase_name(s.phase)
    assert s.tilt > character.params.fall_tilt
    assert s.com[2] > 0.3  # it fell forward, the push's way
    assert rc.EVENT_FELL in [e.type for e in character.poll_events()]
    assert fell_at is not None and fell_at < 2.0


def test_a_fallen_ragdoll_at_rest_says_how_it_lies(world, character):
    # pushed over forward it comes to rest face down, its head ahead (+Z); the event says the same
    # (limp at once: with the protective arms this fall ends on its side)
    assert character.params.protective_arms == 1
    character.set_params(protective_arms=0)
    character.apply_force(rc.BODY_CHEST, (0, 0, 2000.0), 0.1)  # 200 N*s forward
    rest = []
    for frame in range(int(8.0 / DT)):
        world.step(DT)
        rest += [e for e in character.poll_events() if e.type == rc.EVENT_AT_REST]
        if rest:
            break
    assert character.phase == rc.PHASE_FALLEN
    assert [e.value for e in rest] == [rc.LYING_FACE_DOWN]
    assert rc.Event.AT_REST == rest[0].type and rc.event_name(rest[0].type) == "AT_REST"
    x = character.state_ext
    assert x.lying == rc.LYING_FACE_DOWN
    assert abs(x.lying_heading) < 0.8  # the head toward +Z
    character.reset()
    assert character.state_ext.lying == rc.LYING_NONE


def test_protective_arms_put_a_hand_down_before_the_head(world, character):
    # falling forward with the protective arms (the default) a forearm touches the ground first
    first = None
    character.apply_force(rc.BODY_CHEST, (0, 0, 2000.0), 0.1)
    head, forearms = 1 << rc.BODY_HEAD, (1 << rc.BODY_L_FOREARM) | (1 << rc.BODY_R_FOREARM)
    for frame in range(int(4.0 / DT)):
        world.step(DT)
        g = character.state.ground_contacts
        if first is None and g & (head | forearms):
            first = "forearm" if g & forearms else "head"
    assert first == "forearm"
    with pytest.raises(rc.ReactCError) as e:
        character.set_params(protective_arms=2)
    assert e.value.code == rc.ERR_INVALID_ARGUMENT and "protective_arms" in str(e.value)


def _exact_unit_quats():
    # unit quaternions whose float32 normalisation is exact: pass-through must be bit-exact
    return [(0, 0, 0, 1), (1, 0, 0, 0), (0, 1, 0, 0), (0, 0, -1, 0), (0.5, 0.5, 0.5, 0.5),
            (-0.5, 0.5, -0.5, 0.5), (0, 0, 0, -1)]


def test_kinematic_pose_pass_through_is_exact(world, character):
    rng = random.Random(5)
    quats = _exact_unit_quats()
    pose = rc.Pose()
    pose.root_position = (rng.uniform(-3, 3), rng.uniform(0.5, 1.2), rng.uniform(-3, 3))
    pose.root_rotation = rng.choice(quats)
    pose.joint_rotations = [rng.choice(quats) for _ in range(rc.JOINT_COUNT)]
    pose.foot_contact = (rc.CONTACT_OFF, rc.CONTACT_UNKNOWN)
    character.set_target_pose(pose)
    assert bytes(character.get_pose().raw) == bytes(pose.raw)
    for _ in range(10):
        world.step(DT)
        assert character.phase == rc.PHASE_KINEMATIC
        assert bytes(character.get_pose().raw) == bytes(pose.raw)


def test_kinematic_pass_through_of_arbitrary_rotations(world, character):
    # arbitrary rotations come back normalised (the header: "need not be normalised"); the
    # ground correction (params.ground_feet) would stand the bind pose's feet on the ground by
    # leg IK, so it is off here as in test_kinematic.c's pass-through
    character.set_params(ground_feet=0)
    rng = random.Random(11)
    pose = rc.Pose.bind()
    for j in range(rc.JOINT_COUNT):
        q = [rng.uniform(-1, 1) for _ in range(4)]
        for k in range(4):
            pose.raw.joint_rotations[j][k] = 3.0 * q[k]
    character.set_target_pose(pose)
    once = character.get_pose()
    for j in range(rc.JOINT_COUNT):
        q = list(pose.raw.joint_rotations[j])
        n = math.sqrt(sum(x * x for x in q))
        assert list(once.raw.joint_rotations[j]) == pytest.approx([x / n for x in q], abs=1e-6)
    # set again: positions and contacts bit-exact, rotations renormalised again (within an ulp)
    character.set_target_pose(once)
    world.step(DT)
    twice = character.get_pose()
    assert list(twice.raw.root_position) == list(once.raw.root_position)
    assert list(twice.raw.foot_contact) == list(once.raw.foot_contact)
    for j in range(rc.JOINT_COUNT):
        assert list(twice.raw.joint_rotations[j]) == pytest.approx(list(once.raw.joint_rotations[j]), abs=2e-7)


def test_body_transforms_follow_the_kinematic_pose(world, character):
    before = character.body_transforms()
    p0 = [list(v) for v in before.positions]
    pose = character.get_pose()
    pose.raw.root_position[0] += 1.0
    character.set_target_pose(pose)
    after = character.body_transforms()
    for b in range(rc.BODY_COUNT):
        assert after.positions[b][0] == pytest.approx(p0[b][0] + 1.0, abs=1e-5)
        assert after.positions[b][1] == pytest.approx(p0[b][1], abs=1e-5)


def test_reset_returns_to_the_target(world, character):
    target = character.get_pose()
    character.apply_force(rc.BODY_CHEST, (0, 0, 500.0), 0.1)
    run(world, 0.5)
    assert character.phase != rc.PHASE_KINEMATIC
    assert bytes(character.get_pose().raw) != bytes(target.raw)
    character.reset()
    assert character.phase == rc.PHASE_KINEMATIC
    assert bytes(character.get_pose().raw) == bytes(target.raw)


@pytest.mark.skipif(not rc.HAVE_NUMPY, reason="numpy is not installed")
def test_numpy_views_share_memory():
    import numpy as np

    pose = rc.Pose.bind()
    jr = pose.joint_rotations
    assert isinstance(jr, np.ndarray) and jr.shape == (rc.JOINT_COUNT, 4) and jr.dtype == np.float32
    jr[3] = (0, 1, 0, 0)
    assert list(pose.raw.joint_rotations[3]) == [0, 1, 0, 0]
    pose.root_position[1] = 2.5
    assert pose.raw.root_position[1] == 2.5
    assert pose.foot_contact.dtype == np.int32
    t = rc.BodyTransforms()
    t.positions[4] = (1, 2, 3)
    t.rotations[4] = (0, 0, 0, 1)
    assert list(t.raw[4].position) == [1, 2, 3] and list(t.raw[4].rotation) == [0, 0, 0, 1]
    # a Pose filled again in place keeps its views valid
    with rc.World() as w:
        ch = w.add_character(position=(3, 0, 0))
        view = pose.root_position
        ch.get_pose(out=pose)
        assert view[0] == pytest.approx(3.0)
        bt = ch.body_transforms()
        pos = bt.positions
        ch.body_transforms(out=bt)
        assert pos[0][0] == pytest.approx(3.0, abs=0.2)


def test_plain_lists_without_numpy():
    env = dict(os.environ, REACT_C_NO_NUMPY="1")
    code = (
        "import react_c as rc\n"
        "assert not rc.HAVE_NUMPY\n"
        "p = rc.Pose.bind()\n"
        "assert isinstance(p.joint_rotations, list) and len(p.joint_rotations) == 13\n"
        "p.root_position = [1.0, 2.0, 3.0]\n"
        "assert list(p.raw.root_position) == [1.0, 2.0, 3.0]\n"
        "p.joint_rotations = [[0, 0, 0, 1]] * 13\n"
        "with rc.World() as w:\n"
        "    c = w.add_character()\n"
        "    t = c.body_transforms()\n"
        "    assert isinstance(t.positions, list) and len(t.positions[0]) == 3\n"
        "    assert isinstance(c.body_masses(), list)\n"
        "print('ok')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         cwd=str(Path(rc.__file__).resolve().parent.parent))
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


def test_loader_honours_the_environment_variable(tmp_path):
    env = dict(os.environ, REACT_C_LIBRARY=str(tmp_path / "nope.so"))
    code = "import react_c"
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         cwd=str(Path(rc.__file__).resolve().parent.parent))
    assert out.returncode != 0 and "REACT_C_LIBRARY" in out.stderr
    from react_c import _loader

    paths = [str(p) for p in _loader.candidate_paths()]
    assert any(p.endswith(os.path.join("build", "libreact_c.so")) for p in paths) or sys.platform != "linux"


def test_a_moving_animation_absorbs_a_small_push(world, character):
    # the bind pose gliding forward at 1.2 m/s: a small push sways it (no physics) and settles
    pose = character.get_pose()
    events = []

    def glide():
        p = list(pose.raw.root_position)
        p[2] += 1.2 * DT
        pose.root_position = tuple(p)
        character.set_target_pose(pose)
        world.step(DT)
        events.extend(character.poll_events())

    for _ in range(30):
        glide()
    character.apply_impulse(rc.BODY_CHEST, (8.0, 0.0, 0.0))
    glide()
    assert character.phase == rc.PHASE_KINEMATIC and character.state_ext.absorbing == 1
    peak = 0.0
    for _ in range(180):
        glide()
        assert character.phase == rc.PHASE_KINEMATIC
        peak = max(peak, character.state_ext.sway_offset[0])
    kinds = [(e.type, e.value) for e in events]
    assert (rc.EVENT_ABSORBED, 1) in kinds and (rc.EVENT_ABSORBED, 0) in kinds
    assert rc.EVENT_REACT not in [t for t, _ in kinds]
    assert 0.005 < peak < 0.02  # 8 N*s on 70 kg, critically damped at 4 rad/s: about 1 cm
    assert character.state_ext.absorbing == 0
    # with absorb_limit 0 the same push starts the physics
    character.set_params(absorb_limit=0.0)
    character.apply_impulse(rc.BODY_CHEST, (8.0, 0.0, 0.0))
    glide()
    assert character.phase == rc.PHASE_REACTING


# -- 0.3: measured foot loads, torque-only control, the helpers' momentum ---------------------

BODY_WEIGHT = 70.0 * 9.81  # the default character's weight (N)


def test_foot_loads_carry_the_body_weight(world, character):
    pose = character.get_pose()
    character.set_target_pose(pose)
    for _ in range(10):
        world.step(DT)
        assert character.phase == rc.PHASE_KINEMATIC
        assert list(character.state_ext.foot_load) == [0.0, 0.0]  # no solver contact on kinematic feet
    character.activate(go_limp=False)
    for _ in range(20):
        character.set_target_pose(pose)
        world.step(DT)
    phase = character.phase
    assert phase == rc.PHASE_REACTING, rc.phase_name(phase)
    left, right = character.state_ext.foot_load
    assert left > 0.0 and right > 0.0, (left, right)  # standing on both feet
    assert left + right == pytest.approx(BODY_WEIGHT, rel=0.15), (left, right)
    # it stays there while it stands (each reading is one substep's solver force), and reads 0
    # once it blends back to the animation
    blended = False
    for _ in range(120):
        character.set_target_pose(pose)
        world.step(DT)
        phase, load = character.phase, list(character.state_ext.foot_load)
        if phase == rc.PHASE_REACTING:
            assert sum(load) == pytest.approx(BODY_WEIGHT, rel=0.15), load
        else:
            assert phase in (rc.PHASE_BLENDING, rc.PHASE_KINEMATIC), rc.phase_name(phase)
            assert load == [0.0, 0.0]
            blended = True
    assert blended, "the unpushed character never handed back"
    character.reset()
    assert list(character.state_ext.foot_load) == [0.0, 0.0]


def _chest_push_helpers(world, character, torque_only):
    """torque_only set through the params API, then a 20 N*s chest push forward (200 N for 0.1 s)
    on a standing character; the largest |assist.pin_force| and |helper_momentum| seen over 2 s,
    and the last state."""
    character.set_params(torque_only=torque_only)
    assert character.params.torque_only == torque_only
    run(world, 0.1)
    character.apply_force(rc.BODY_CHEST, (0.0, 0.0, 200.0), 0.1)
    pin = momentum = yaw = ratio = 0.0
    reacted = False
    for _ in range(int(round(2.0 / DT))):
        world.step(DT)
        s, x = character.state, character.state_ext
        reacted = reacted or s.phase != rc.PHASE_KINEMATIC
        pin = max(pin, max(abs(v) for v in s.assist.pin_force), s.assist.peak_pin)
        momentum = max(momentum, max(abs(v) for v in x.helper_momentum))
        yaw = max(yaw, abs(x.helper_yaw_momentum))
        ratio = max(ratio, x.pin_friction_ratio)
    assert reacted, "the push did not start the physics"
    return pin, momentum, yaw, ratio


def test_torque_only_adds_no_external_helper_momentum(world, character):
    assert rc.default_params().torque_only == 0 and character.params.torque_only == 0
    pin, momentum, yaw, ratio = _chest_push_helpers(world, character, 1)
    assert pin == 0.0, "a pin force acted with torque_only"
    assert momentum == 0.0, "helper_momentum is not 0 with torque_only"
    assert yaw == 0.0 and ratio == 0.0  # the yaw torque is internal; no pin acted


def test_without_torque_only_the_helpers_add_momentum():
    with rc.World() as world:
        character = world.add_character()
        pin, momentum, yaw, ratio = _chest_push_helpers(world, character, 0)
    assert momentum > 1e-3, "the same push with the paper's helpers left helper_momentum 0"


def test_torque_only_2_is_refused_and_params_unchanged(world, character):
    before = bytes(character.get_params())
    with pytest.raises(rc.ReactCError) as e:
        character.set_params(torque_only=2)
    assert e.value.code == rc.ERR_INVALID_ARGUMENT and e.value.name == "RC_ERR_INVALID_ARGUMENT"
    assert "torque_only" in e.value.message, e.value.message
    assert bytes(character.get_params()) == before
    assert character.params.torque_only == 0
    with pytest.raises(rc.ReactCError) as e:
        world.add_character(params={"torque_only": 2})
    assert e.value.code == rc.ERR_INVALID_ARGUMENT
    assert world.character_count == 1
