"""Bad input: every kind is reported as ReactCError with the library's code and message, and
nothing crashes. Raw (_native) calls are used where only they can pass a NULL pointer."""
import ctypes
import math
from ctypes import byref, c_double, c_float, c_int32, c_uint32

import pytest

import react_c as rc
from react_c import _native as N

NAN = float("nan")
INF = float("inf")


def raises(code, fn, *args, **kwargs):
    with pytest.raises(rc.ReactCError) as e:
        fn(*args, **kwargs)
    err = e.value
    assert err.code == code, f"{err} (expected {rc.result_string(code)})"
    assert err.name == rc.result_string(code)
    assert err.message, "the library gave no message"
    assert isinstance(err, Exception) and err.args == (err.code, err.name, err.message)
    return err


# -- NULL ------------------------------------------------------------------------------------


def test_null_arguments(world, character):
    w, c = world.id, character.id
    NULL = rc.ERR_NULL_ARGUMENT
    h = N.rc_world_id()
    raises(NULL, N.rc_world_create, None, byref(h))
    raises(NULL, N.rc_world_create, byref(rc.default_world_def()), None)
    raises(NULL, N.rc_world_get_time, w, None)
    raises(NULL, N.rc_world_set_gravity, w, None)
    raises(NULL, N.rc_world_get_character_count, w, None)
    raises(NULL, N.rc_worlds_step, None, 1, 0.01, None)
    raises(NULL, N.rc_body_from_name, None, byref(c_int32()))
    raises(NULL, rc.body_from_name, None)
    raises(NULL, N.rc_joint_limits, 0, None)
    raises(NULL, N.rc_bind_pose, 1.75, None)
    raises(NULL, N.rc_resolve_proportions, None, byref(N.rc_proportions()))
    raises(NULL, N.rc_character_create, w, None, byref(N.rc_character_id()))
    raises(NULL, N.rc_character_create, w, byref(rc.default_character_def()), None)
    raises(NULL, N.rc_character_get_world, c, None)
    raises(NULL, N.rc_character_get_user_data, c, None)
    raises(NULL, character.set_target_pose, None)
    raises(NULL, N.rc_characters_set_target_poses, None, None, 1)
    raises(NULL, N.rc_character_get_pose, c, None)
    raises(NULL, N.rc_characters_get_poses, None, None, 1)
    raises(NULL, N.rc_character_get_body_transforms, c, None, 14, byref(c_int32()))
    raises(NULL, N.rc_character_get_body_transforms, c, (N.rc_transform * 14)(), 14, None)
    raises(NULL, N.rc_character_get_body_sizes, c, None, 14, byref(c_int32()))
    raises(NULL, N.rc_character_get_body_masses, c, None, 14, byref(c_int32()))
    raises(NULL, N.rc_character_apply_force, c, 0, None, None, 0, 0.1)
    raises(NULL, N.rc_character_apply_impulse, c, 0, None, None, 0)
    raises(NULL, N.rc_character_get_params, c, None)
    raises(NULL, N.rc_character_set_params, c, None)
    raises(NULL, N.rc_character_get_state, c, None)
    raises(NULL, N.rc_character_get_state_ext, c, None)
    raises(NULL, N.rc_character_poll_events, c, None, 4, byref(c_int32()))
    raises(NULL, N.rc_character_poll_events, c, None, 0, None)


# -- stale and null handles ------------------------------------------------------------------


def test_closed_world_is_an_invalid_handle():
    w = rc.World()
    c = w.add_character()
    w.close()
    H = rc.ERR_INVALID_HANDLE
    err = raises(H, w.step, 1 / 60)
    assert "rc_world_step" in err.message
    raises(H, lambda: w.time)
    raises(H, lambda: w.character_count)
    raises(H, w.set_gravity, (0, -9.81, 0))
    raises(H, w.add_character)
    raises(H, N.rc_world_destroy, w.id)
    # its characters went with it
    assert not c.valid
    raises(H, c.get_pose)
    raises(H, c.apply_force, 0, (1, 0, 0), 0.1)
    raises(H, lambda: c.state)
    c.close()  # no-op, no error


def test_closed_character_is_an_invalid_handle(world):
    c = world.add_character()
    c.close()
    H = rc.ERR_INVALID_HANDLE
    raises(H, c.set_target_pose, rc.Pose.bind())
    raises(H, c.get_pose)
    raises(H, c.body_transforms)
    raises(H, c.body_sizes)
    raises(H, c.body_masses)
    raises(H, c.body_count)
    raises(H, c.apply_force, 0, (1, 0, 0), 0.1)
    raises(H, c.apply_impulse, 0, (1, 0, 0))
    raises(H, c.reset)
    raises(H, c.activate)
    raises(H, c.get_params)
    raises(H, c.set_params, rc.default_params())
    raises(H, c.get_state)
    raises(H, c.get_state_ext)
    raises(H, lambda: c.state_ext)
    raises(H, c.poll_events)
    raises(H, lambda: c.user_data)
    raises(H, c.world_id)
    raises(H, N.rc_character_destroy, c.id)
    raises(H, rc.Character.get_poses, [c])
    raises(H, rc.Character.set_target_poses, [c], [rc.Pose.bind()])


def test_null_and_forged_handles(world, character):
    H = rc.ERR_INVALID_HANDLE
    raises(H, N.rc_world_step, N.rc_world_id(), 0.01, None)
    raises(H, N.rc_world_step, N.rc_world_id(world.id.index1, world.id.generation + 1), 0.01, None)
    raises(H, N.rc_world_step, N.rc_world_id(100000, 1), 0.01, None)
    raises(H, N.rc_world_step, N.rc_world_id(-5, 1), 0.01, None)
    raises(H, N.rc_character_reset, N.rc_character_id())
    raises(H, N.rc_character_reset, N.rc_character_id(character.id.index1, character.id.generation + 7))
    raises(H, N.rc_character_create, N.rc_world_id(), byref(rc.default_character_def()), byref(N.rc_character_id()))
    assert N.rc_world_is_valid(N.rc_world_id()) == 0
    assert N.rc_character_is_valid(N.rc_character_id()) == 0


def test_slot_reuse_keeps_old_handles_stale():
    a = rc.World()
    old = a.id
    a.close()
    b = rc.World()
    try:
        if b.id.index1 == old.index1:
            assert b.id.generation != old.generation
        raises(rc.ERR_INVALID_HANDLE, N.rc_world_step, old, 0.01, None)
        b.step(0.01)
    finally:
        b.close()


# -- NaN and infinity ------------------------------------------------------------------------


def test_not_finite(world, character):
    F = rc.ERR_NOT_FINITE
    raises(F, world.step, NAN)
    raises(F, world.set_gravity, (0, NAN, 0))
    raises(F, world.set_gravity, (INF, 0, 0))
    raises(F, rc.World, gravity=(0, NAN, 0))
    raises(F, rc.World, substep=NAN)
    raises(F, world.add_character, height=NAN)
    raises(F, world.add_character, position=(0, INF, 0))
    raises(F, world.add_character, proportions={"thigh": NAN})
    raises(F, world.add_character, params={"c_v": NAN})
    raises(F, character.apply_force, 0, (NAN, 0, 0), 0.1)
    raises(F, character.apply_force, 0, (1, 0, 0), NAN)
    raises(F, character.apply_force, 0, (1, 0, 0), 0.1, point=(0, NAN, 0))
    raises(F, character.apply_impulse, 0, (0, 0, INF))
    raises(F, character.set_params, kp=[NAN] * rc.JOINT_COUNT)
    raises(F, rc.Pose.bind, NAN)
    for field, index in (("root_position", 1), ("root_rotation", 3)):
        p = rc.Pose.bind()
        getattr(p.raw, field)[index] = NAN
        raises(F, character.set_target_pose, p)
    p = rc.Pose.bind()
    p.raw.joint_rotations[5][0] = INF
    raises(F, character.set_target_pose, p)
    raises(F, rc.Character.set_target_poses, [character], [p])
    # nothing changed
    assert character.pose == rc.Pose.bind() or character.phase == rc.PHASE_KINEMATIC


# -- out of range ------------------------------------------------------------------------------


def test_out_of_range(world, character):
    A = rc.ERR_INVALID_ARGUMENT
    raises(A, world.step, -0.1)
    raises(A, world.step, 11.0)
    raises(A, world.set_gravity, (0, -2000, 0))
    raises(A, rc.World, substep=1.0)
    raises(A, rc.World, max_substeps=0)
    raises(A, rc.World, solver_iterations=0)
    raises(A, rc.World, ground_enabled=2)
    raises(A, rc.World, erp=1.5)
    raises(A, world.add_character, height=10.0)
    raises(A, world.add_character, height=0.1)
    raises(A, world.add_character, mass=1.0)
    raises(A, world.add_character, self_collision=3)
    raises(A, world.add_character, proportions={"thigh": -0.1})
    raises(A, world.add_character, params={"placement": 9})
    raises(A, world.add_character, params={"max_steps": -1})
    raises(A, rc.Pose.bind, 5.0)
    raises(A, rc.joint_limits, rc.JOINT_COUNT)
    raises(A, rc.joint_limits, -1)
    raises(A, character.apply_force, rc.BODY_COUNT, (1, 0, 0), 0.1)
    raises(A, character.apply_force, -1, (1, 0, 0), 0.1)
    raises(A, character.apply_force, 0, (1, 0, 0), 0.0)
    raises(A, character.apply_force, 0, (1, 0, 0), 61.0)
    raises(A, character.apply_force, 0, (1e7, 0, 0), 0.1)
    raises(A, character.apply_force, 0, (1, 0, 0), 0.1, point=(0, 0, 0), space=7)
    raises(A, character.apply_impulse, 0, (1e5, 0, 0))
    raises(A, N.rc_character_activate, character.id, 2)
    raises(A, character.set_params, fall_tilt=10.0)
    raises(A, N.rc_worlds_step, (N.rc_world_id * 1)(world.id), -1, 0.01, None)
    raises(A, N.rc_characters_set_target_poses, (N.rc_character_id * 1)(character.id), (N.rc_pose * 1)(), -1)
    raises(A, N.rc_characters_get_poses, (N.rc_character_id * 1)(character.id), (N.rc_pose * 1)(), -1)
    raises(A, N.rc_character_poll_events, character.id, (N.rc_event * 1)(), -1, byref(c_int32()))
    raises(A, rc.set_log_callback, None, 9)
    p = rc.Pose.bind()
    p.raw.joint_rotations[2][3] = 0.0  # a zero quaternion
    raises(A, character.set_target_pose, p)
    p = rc.Pose.bind()
    p.raw.foot_contact[0] = 5
    raises(A, character.set_target_pose, p)
    p = rc.Pose.bind()
    p.raw.root_position[0] = 1e6
    raises(A, character.set_target_pose, p)


def test_unknown_name_and_small_buffer_and_bad_def(world, character):
    raises(rc.ERR_UNKNOWN_NAME, rc.body_from_name, "tail")
    raises(rc.ERR_UNKNOWN_NAME, rc.body_from_name, "")
    raises(rc.ERR_UNKNOWN_NAME, character.apply_force, "tail", (1, 0, 0), 0.1)
    n = c_int32(0)
    err = raises(rc.ERR_BUFFER_TOO_SMALL, N.rc_character_get_body_transforms, character.id, (N.rc_transform * 5)(), 5, byref(n))
    assert n.value == rc.BODY_COUNT and "5" in err.message
    raises(rc.ERR_BUFFER_TOO_SMALL, N.rc_character_get_body_masses, character.id, (c_float * 13)(), 13, byref(n))
    # capacity counts bodies (3 floats each), not floats
    raises(rc.ERR_BUFFER_TOO_SMALL, N.rc_character_get_body_sizes, character.id, (c_float * 39)(), 13, byref(n))
    d = rc.default_world_def()
    d.struct_size = 3
    raises(rc.ERR_BAD_DEF, rc.World, d)
    d.struct_size = 100000
    raises(rc.ERR_BAD_DEF, rc.World, d)
    cd = rc.default_character_def()
    cd.struct_size = 0
    raises(rc.ERR_BAD_DEF, world.add_character, cd)
    p = rc.default_params()
    p.struct_size = 0
    raises(rc.ERR_BAD_DEF, character.set_params, p)
    raises(rc.ERR_BAD_DEF, N.rc_resolve_proportions, byref(cd), byref(N.rc_proportions()))


def test_state_ext_struct_size_out_of_range_is_refused(character):
    full_size = ctypes.sizeof(N.rc_character_state_ext)
    for size in (0, 4, 7, full_size + 1, full_size + 4, 0xFFFFFFFF):
        x = N.rc_character_state_ext()
        x.struct_size = size
        err = raises(rc.ERR_INVALID_ARGUMENT, N.rc_character_get_state_ext, character.id, byref(x))
        assert "struct_size" in err.message, err.message
    # the handle is checked too once the size is right; a bad size on a stale handle is refused
    raises(rc.ERR_INVALID_HANDLE, N.rc_character_get_state_ext, N.rc_character_id(), byref(N.rc_character_state_ext()))


def test_wrong_state(world, character):
    raises(rc.ERR_INVALID_ARGUMENT, rc.World, thread_count=65)
    character.activate(go_limp=True)
    raises(rc.ERR_WRONG_STATE, character.activate)
    character.reset()
    character.activate()  # fine again


def test_failed_create_leaves_null_handles(world):
    h = N.rc_world_id(9, 9)
    d = rc.default_world_def(substep=1.0)
    with pytest.raises(rc.ReactCError):
        N.rc_world_create(byref(d), byref(h))
    assert h.index1 == 0 and h.generation == 0
    c = N.rc_character_id(9, 9)
    with pytest.raises(rc.ReactCError):
        N.rc_character_create(world.id, byref(rc.default_character_def(height=99.0)), byref(c))
    assert not c


def test_binding_side_checks():
    with rc.World() as w:
        ch = w.add_character()
        with pytest.raises(ValueError):
            ch.apply_force(0, (1, 0), 0.1)
        with pytest.raises(ValueError):
            ch.poll_events(-1)
        with pytest.raises(ValueError):
            rc.Pose().root_position = (1, 2)
        with pytest.raises(TypeError):
            w.add_character(hieght=1.8)


def test_error_text():
    err = raises(rc.ERR_UNKNOWN_NAME, rc.body_from_name, "tail")
    assert str(err).startswith("RC_ERR_UNKNOWN_NAME (-9): ")
    assert err.function == "rc_body_from_name"
