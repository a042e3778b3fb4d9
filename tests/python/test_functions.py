"""Each public function, called through the Pythonic layer (and the raw layer where it adds
something), with its results checked against the header's promises."""
import ctypes
import math
import sys

import numpy as np
import pytest

import react_c as rc
from react_c import _native as N


def test_version_and_build_info():
    assert rc.version() == rc.VERSION
    assert rc.version_string() == f"{rc.VERSION_MAJOR}.{rc.VERSION_MINOR}.{rc.VERSION_PATCH}"
    assert "ODE" in rc.build_info()


def test_result_strings_name_every_code():
    codes = {k: v for k, v in vars(rc.constants).items() if (k == "OK" or k.startswith("ERR_")) and isinstance(v, int)}
    assert len(codes) == 16
    for name, code in codes.items():
        assert rc.result_string(code) == "RC_" + name
    assert rc.result_string(12345) == "RC_ERR_UNKNOWN_RESULT"


def test_last_error_is_empty_after_success():
    with pytest.raises(rc.ReactCError):
        rc.body_from_name("no_such_body")
    assert "no_such_body" in rc.last_error()
    rc.body_from_name("pelvis")
    assert rc.last_error() == ""


def test_body_and_joint_names_match_constants():
    for i, name in enumerate(rc.BODY_NAMES):
        assert rc.body_name(i) == name
        assert rc.body_from_name(name) == i
    for j, name in enumerate(rc.JOINT_NAMES):
        assert rc.joint_name(j) == name
    assert rc.body_name(rc.BODY_COUNT) == "" and rc.body_name(-1) == ""
    assert rc.joint_name(rc.JOINT_COUNT) == "" and rc.joint_name(-1) == ""
    # every RC_BODY_* / RC_JOINT_* constant names the body/joint the library calls by that name
    for key, value in vars(rc.constants).items():
        if not isinstance(value, int) or key in ("BODY_COUNT", "JOINT_COUNT"):
            continue
        if key.startswith("BODY_"):
            assert rc.body_name(value) == _c_name_to_library_name(key[5:]), key
        if key.startswith("JOINT_"):
            assert rc.joint_name(value) == _c_name_to_library_name(key[6:]), key


def _c_name_to_library_name(suffix):
    # RC_BODY_L_UPPER_ARM -> "left_upper_arm"
    words = suffix.lower()
    if words.startswith("l_"):
        return "left_" + words[2:]
    if words.startswith("r_"):
        return "right_" + words[2:]
    return words


def test_body_aliases():
    assert rc.body_from_name("belly") == rc.BODY_ABDOMEN
    assert rc.body_from_name("left_shoulder") == rc.BODY_L_UPPER_ARM
    assert rc.body_from_name("right_shoulder") == rc.BODY_R_UPPER_ARM
    assert rc.body_from_name("left_hand") == rc.BODY_L_FOREARM
    assert rc.body_from_name("right_hand") == rc.BODY_R_FOREARM


def test_skeleton_tree():
    assert rc.body_parent(rc.BODY_PELVIS) == -1
    assert rc.body_parent(rc.BODY_COUNT) == -1
    # body i > 0 hangs from its parent by joint i - 1
    for body in range(1, rc.BODY_COUNT):
        assert 0 <= rc.body_parent(body) < body
    assert rc.body_parent(rc.BODY_L_FOOT) == rc.BODY_L_SHIN
    assert rc.body_parent(rc.BODY_HEAD) == rc.BODY_CHEST
    for j in range(rc.JOINT_COUNT):
        dof = rc.joint_dof(j)
        assert dof in (1, 2)
        lo, hi, lo2, hi2 = rc.joint_limits(j)
        assert lo <= 0 <= hi
        if dof == 1:
            assert lo2 == 0 and hi2 == 0
    assert rc.joint_dof(rc.JOINT_COUNT) == 0
    assert rc.joint_dof(rc.JOINT_L_KNEE) == 1 and rc.joint_dof(rc.JOINT_L_HIP) == 2


def test_defaults_come_from_the_library():
    wd = rc.default_world_def()
    assert wd.struct_size == rc.struct_size("rc_world_def")
    assert list(wd.gravity) == pytest.approx([0, -9.81, 0])
    params = rc.default_params()
    assert params.struct_size == rc.struct_size("rc_params")
    cd = rc.default_character_def()
    assert cd.struct_size == rc.struct_size("rc_character_def")
    assert cd.params.struct_size == params.struct_size
    assert bytes(cd.params) == bytes(params)
    # overrides through keywords, nested ones through dicts
    cd2 = rc.default_character_def(height=1.6, params={"c_v": 0.25}, position=(1, 0, 2))
    assert cd2.height == pytest.approx(1.6) and cd2.params.c_v == pytest.approx(0.25)
    assert list(cd2.position) == [1, 0, 2]
    with pytest.raises(TypeError):
        rc.default_world_def(no_such_field=1)


def _pushed_pose_bytes(**world_fields):
    """A character pushed in a world made with these def fields: its output pose after 1 s."""
    with rc.World(**world_fields) as w:
        a = w.add_character(position=(0, 0, 0))
        b = w.add_character(position=(3, 0, 0))
        a.apply_force(rc.BODY_ABDOMEN, (0, 0, 600), duration=0.1)
        b.apply_force(rc.BODY_CHEST, (-500, 0, 0), duration=0.1)
        for _ in range(60):
            w.step(1 / 60)
        poses = (N.rc_pose * 2)()
        N.rc_characters_get_poses((N.rc_character_id * 2)(a.id, b.id), poses, 2)
        return bytes(poses)


def test_world_def_thread_count_and_task_fields():
    wd = rc.default_world_def()
    assert wd.thread_count == 1
    assert wd.enqueue_task is None and wd.finish_task is None and wd.user_task_context is None
    # the pointer fields sit where the library says (a value written through ctypes lands there)
    wd = rc.default_world_def(user_task_context=0x1234, thread_count=3)
    raw = bytes(wd)
    off = rc.struct_offset("rc_world_def", "user_task_context")
    assert int.from_bytes(raw[off : off + ctypes.sizeof(ctypes.c_void_p)], sys.byteorder) == 0x1234
    off = rc.struct_offset("rc_world_def", "thread_count")
    assert int.from_bytes(raw[off : off + 4], sys.byteorder) == 3
    # World(thread_count=...) reaches rc_world_create: 0 means 1 (same simulation), and 2 or 4
    # workers of the built-in pool step bit for bit as 1
    one = _pushed_pose_bytes(thread_count=1)
    assert _pushed_pose_bytes(thread_count=0) == one
    assert _pushed_pose_bytes() == one
    for n in (2, 4):
        assert _pushed_pose_bytes(thread_count=n) == one, f"thread_count {n} differs from 1"
    with pytest.raises(rc.ReactCError) as e:
        rc.World(thread_count=65)  # beyond [1, 64]
    assert "thread_count" in e.value.message


def test_resolve_proportions():
    p = rc.resolve_proportions()
    assert all(v > 0 for v in p.to_dict().values())
    tall = rc.resolve_proportions(height=2.0)
    assert tall.thigh > p.thigh
    fixed = rc.resolve_proportions(proportions={"thigh": 0.5})
    assert fixed.thigh == pytest.approx(0.5)


def test_bind_pose():
    p = rc.Pose.bind()
    assert list(p.raw.root_rotation) == [0, 0, 0, 1]
    assert all(list(q) == [0, 0, 0, 1] for q in p.raw.joint_rotations)
    assert list(p.raw.foot_contact) == [rc.CONTACT_ON, rc.CONTACT_ON]
    assert 0.5 < p.raw.root_position[1] < 1.5
    small = rc.Pose.bind(1.0)
    assert small.raw.root_position[1] < p.raw.root_position[1]


def test_world_lifecycle_and_queries():
    with rc.World(gravity=(0, -9.0, 0)) as w:
        assert w.valid and bool(w.id)
        assert w.time == 0.0
        assert w.character_count == 0
        n = w.step(1 / 60)
        assert n == 8  # 1/60 s in 1/480 s substeps
        assert w.time == pytest.approx(n * rc.default_world_def().substep, rel=1e-6)
        w.set_gravity((0, -1.62, 0))
        a = w.add_character()
        b = rc.Character(w, user_data=7, position=(2, 0, 0))
        assert w.character_count == 2
        assert set(w.characters) == {a, b}
        assert b.user_data == 7 and a.user_data == 0
        assert b.world is w and b.world_id() == w.id
        b.close()
        b.close()  # idempotent
        assert w.character_count == 1 and not b.valid
    assert not w.valid and not a.valid
    w.close()  # idempotent


def test_step_all():
    worlds = [rc.World() for _ in range(3)]
    for w in worlds:
        w.add_character()
    rc.World.step_all(worlds, 0.1)
    substep = rc.default_world_def().substep
    assert all(w.time == pytest.approx(0.1, abs=1.01 * substep) for w in worlds)
    worlds[1].close()
    with pytest.raises(rc.ReactCError) as e:
        rc.World.step_all(worlds, 0.1)
    assert e.value.code == rc.ERR_INVALID_HANDLE and e.value.failed_index == 1
    for w in worlds:
        w.close()


def test_character_queries(character):
    assert character.valid
    assert character.body_count() == rc.BODY_COUNT
    sizes = character.body_sizes()
    masses = character.body_masses()
    assert len(sizes) == rc.BODY_COUNT and len(sizes[0]) == 3
    assert sum(masses) == pytest.approx(rc.default_character_def().mass, rel=1e-4)
    t = character.body_transforms()
    assert len(t) == rc.BODY_COUNT
    head, foot = t[rc.BODY_HEAD].position[1], t[rc.BODY_L_FOOT].position[1]
    assert head > 1.4 and foot < 0.2
    for q in t.rotations:
        assert math.isclose(sum(x * x for x in q), 1.0, rel_tol=1e-5)
    # left is +X
    assert t[rc.BODY_L_THIGH].position[0] > 0 > t[rc.BODY_R_THIGH].position[0]


def test_params_round_trip(character):
    p = character.params
    assert p.struct_size == rc.struct_size("rc_params")
    character.set_params(c_v=0.42, max_steps=3)
    q = character.get_params()
    assert q.c_v == pytest.approx(0.42) and q.max_steps == 3
    p.c_d = 0.2
    character.params = p
    assert character.params.c_d == pytest.approx(0.2)


def test_state_and_events_in_kinematic(character):
    s = character.state
    assert s.phase == rc.PHASE_KINEMATIC and character.phase == rc.PHASE_KINEMATIC
    assert s.step_phase == rc.STEP_NONE
    assert 0.8 < s.com[1] < 1.2
    assert character.poll_events() == []
    assert character.poll_events(0) == []


def test_state_ext_in_kinematic(character):
    x = character.state_ext
    assert isinstance(x, N.rc_character_state_ext)
    assert x.struct_size == ctypes.sizeof(N.rc_character_state_ext) == 68
    assert x.lying == rc.LYING_NONE and x.lying_heading == 0.0
    assert x.absorbing == 0 and list(x.sway_offset) == [0.0, 0.0, 0.0]
    assert list(x.foot_load) == [0.0, 0.0] and list(x.helper_momentum) == [0.0, 0.0, 0.0]
    assert x.helper_yaw_momentum == 0.0 and x.pin_friction_ratio == 0.0
    assert x.get_up_progress == 0.0 and x.get_up_force == 0.0
    assert x.hit_bodies == 0
    # a constructed struct carries its own size; get_state_ext(out) fills it (and sets the size)
    assert N.rc_character_state_ext().struct_size == ctypes.sizeof(N.rc_character_state_ext)
    out = N.rc_character_state_ext(struct_size=0)
    assert character.get_state_ext(out) is out and out.struct_size == ctypes.sizeof(out)
    # rc_character_state is the 0.1 layout: the moved fields say where they went
    assert ctypes.sizeof(N.rc_character_state) == rc.struct_size("rc_character_state") == 4 * 43
    assert [f for f, *_ in N.rc_character_state._fields_][-1] == "last_step_length"
    for name in ("absorbing", "sway_offset", "foot_load", "helper_momentum", "helper_yaw_momentum", "pin_friction_ratio"):
        with pytest.raises(AttributeError, match="rc_character_state_ext"):
            getattr(character.state, name)
    with pytest.raises(AttributeError):
        character.state.no_such_field


def _ext_bytes(character, size):
    """rc_character_get_state_ext on the raw function with struct_size = size, into a struct
    filled with 0xAB: the struct's bytes afterwards."""
    x = N.rc_character_state_ext()
    ctypes.memset(ctypes.addressof(x), 0xAB, ctypes.sizeof(x))
    x.struct_size = size
    N.rc_character_get_state_ext(character.id, ctypes.byref(x))
    return bytes(x)


def test_state_ext_writes_only_struct_size_bytes(world, character):
    full_size = ctypes.sizeof(N.rc_character_state_ext)
    # pushed and stepped for a while so that the fields are not all 0
    character.apply_force(rc.BODY_CHEST, (0.0, 0.0, 200.0), 0.1)
    for _ in range(30):
        world.step(1 / 60)
    full = _ext_bytes(character, full_size)
    assert full[:4] == full_size.to_bytes(4, sys.byteorder)
    assert b"\xab\xab\xab\xab" not in full  # every field was written
    assert any(full[4 * 5:])  # foot_load / helper_momentum: it was reacting
    # 8 (struct_size and absorbing): bytes 8.. untouched
    got = _ext_bytes(character, 8)
    assert got[:4] == (8).to_bytes(4, sys.byteorder)
    assert got[4:8] == full[4:8]  # absorbing, written
    assert got[8:] == b"\xab" * (full_size - 8)
    # every accepted size: the first size bytes are the state, the rest untouched
    for size in range(8, full_size + 1):
        got = _ext_bytes(character, size)
        assert got[:4] == size.to_bytes(4, sys.byteorder), size
        assert got[4:size] == full[4:size], size
        assert got[size:] == b"\xab" * (full_size - size), size


def test_bulk_pose_calls(world):
    chars = [world.add_character(position=(i, 0, 0)) for i in range(3)]
    poses = rc.Character.get_poses(chars)
    assert [p.raw.root_position[0] for p in poses] == pytest.approx([0, 1, 2])
    for p in poses:
        p.raw.root_position[2] = 5.0
    rc.Character.set_target_poses(chars, poses)
    assert all(c.pose.raw.root_position[2] == 5.0 for c in chars)
    with pytest.raises(ValueError):
        rc.Character.set_target_poses(chars, poses[:2])


def test_forces_impulses_activate_reset(world, character):
    character.apply_impulse("belly", (0, 0, 5.0))
    character.apply_impulse(rc.BODY_CHEST, (0, 0, 1.0), point=(0, 0.05, 0), space=rc.SPACE_LOCAL)
    character.apply_force(rc.BODY_PELVIS, (10, 0, 0), 0.05, point=character.body_transforms()[0].position)
    world.step(1 / 60)
    assert character.phase == rc.PHASE_REACTING
    character.reset()
    assert character.phase == rc.PHASE_KINEMATIC
    character.activate()
    assert character.phase == rc.PHASE_REACTING
    character.reset()
    character.activate(go_limp=True)
    assert character.phase == rc.PHASE_FALLEN
    events = [e.type for e in character.poll_events()]
    assert rc.EVENT_REACT in events and rc.EVENT_RESET in events and rc.EVENT_FELL in events
    assert all(rc.event_name(t) != "?" for t in events)


def test_log_callback_receives_messages():
    got = []
    rc.set_log_callback(lambda level, msg: got.append((level, msg)), rc.LOG_DEBUG)
    try:
        with pytest.raises(rc.ReactCError):
            rc.body_from_name("tail")
        assert any(level == rc.LOG_DEBUG and "tail" in msg for level, msg in got)
        got.clear()
        with rc.World() as w:
            w.step(1.0)  # more substeps than max_substeps: the rest is dropped, with a warning
        assert any(level == rc.LOG_WARNING and "dropped" in msg for level, msg in got)
    finally:
        rc.set_log_callback(None)
    got.clear()
    with pytest.raises(rc.ReactCError):
        rc.body_from_name("tail")
    assert got == []


def test_log_callback_exception_does_not_escape(capfd):
    def bad(level, msg):
        raise RuntimeError("boom in callback")

    rc.set_log_callback(bad, rc.LOG_DEBUG)
    try:
        with pytest.raises(rc.ReactCError):
            rc.body_from_name("tail")
    finally:
        rc.set_log_callback(None)
    assert "boom in callback" in capfd.readouterr().err


def test_raw_layer_handles_and_repr():
    h = N.rc_world_id()
    assert not h and h == N.rc_world_id(0, 0)
    assert "index1=0" in repr(h)
    assert {N.rc_world_id(1, 2): 1}[N.rc_world_id(1, 2)] == 1
    d = rc.default_world_def()
    assert d.copy().to_dict() == d.to_dict()


def test_alignment_round_trip(character):
    a = character.alignment
    assert list(a.position) == [0.0, 0.0, 0.0] and a.rotation[3] == 1.0
    t = rc._native.rc_transform()
    t.position[0] = 0.5
    t.rotation[1] = 0.2588190  # 30 degrees about +Y
    t.rotation[3] = 0.9659258
    character.alignment = t
    b = character.alignment
    assert abs(b.position[0] - 0.5) < 1e-6
    assert abs(b.rotation[1] - 0.2588190) < 1e-5

    pose = character.pose  # KINEMATIC: the target (at the origin) moved by the alignment
    assert abs(pose.root_position[0] - 0.5) < 1e-5
    character.clear_alignment()
    assert abs(character.alignment.position[0]) < 1e-9
    bad = rc._native.rc_transform()
    with pytest.raises(rc.ReactCError) as e:
        character.alignment = bad  # a zero quaternion
    assert e.value.code == rc.ERR_INVALID_ARGUMENT


def test_level_of_detail():
    with rc.World() as w:
        c = w.add_character()
        assert c.lod == 1
        c.lod = 3
        assert c.lod == 3
        with pytest.raises(rc.ReactCError) as e:
            c.lod = 9
        assert e.value.code == rc.ERR_INVALID_ARGUMENT and "lod" in e.value.message
        assert c.lod == 3
        c.lod = 0  # frozen: its bodies stay, a push is refused
        before = bytes(c.body_transforms().raw)
        with pytest.raises(rc.ReactCError) as e:
            c.activate()
        assert e.value.code == rc.ERR_WRONG_STATE and "frozen" in e.value.message
        pose = c.pose
        pose.raw.root_position[0] += 1.0  # a new target: kept, not followed
        c.set_target_pose(pose)
        w.step(0.5)
        assert bytes(c.body_transforms().raw) == before
        c.lod = 1
        c.activate()
        w.step(1.0 / 60.0)
        assert c.phase == rc.PHASE_REACTING


def test_pose_batch_and_character_group_match_per_character_calls():
    with rc.World() as w:
        cs = [w.add_character(position=(2.0 * i, 0.0, 0.0)) for i in range(4)]
        group = rc.CharacterGroup(cs)
        batch = group.get_poses()
        assert len(batch) == 4 and batch.root_positions.shape == (4, 3)
        assert batch.joint_rotations.shape == (4, rc.JOINT_COUNT, 4)
        for i, c in enumerate(cs):  # the same bytes as the per-character call
            assert bytes(batch[i].raw) == bytes(c.get_pose().raw)
        # one numpy operation moves every target; the views write the C array
        batch.root_positions[:, 2] += np.float32(0.25)
        assert abs(float(batch.raw[2].root_position[2]) - float(cs[2].get_pose().raw.root_position[2]) - 0.25) < 1e-6
        group.set_target_poses(batch)
        w.step(1.0 / 60.0)
        out = rc.PoseBatch(4)
        assert group.get_poses(out) is out
        for i, c in enumerate(cs):
            assert bytes(out[i].raw) == bytes(c.get_pose().raw)
            assert abs(float(out.root_positions[i, 2]) - float(batch.root_positions[i, 2])) < 1e-6
        with pytest.raises(ValueError):
            group.set_target_poses(rc.PoseBatch(3))
        with pytest.raises(ValueError):
            group.get_poses(rc.PoseBatch(5))
        filled = rc.PoseBatch(3, rc.Pose.bind())
        assert all(bytes(filled[k].raw) == bytes(rc.Pose.bind().raw) for k in range(3))
