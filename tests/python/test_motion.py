"""The motion API (react_c_motion.h) through the Motion class: a synthetic skeleton made by the
binding (always available) and the CMU clips in data/mocap/cmu."""
import math
from ctypes import byref, c_float, c_int32
from pathlib import Path

import pytest

import react_c as rc
from react_c import _native as N

from conftest import REPO

CMU = REPO / "data" / "mocap" / "cmu"
CMU_SCALE = 0.056444


@pytest.fixture
def skeleton():
    m = rc.Motion.from_text(rc.humanoid_skeleton_bvh())
    yield m
    m.close()


def test_defaults_from_the_library():
    c = rc.default_contact_def()
    assert c.struct_size == ctypes_size("rc_contact_def") and c.min_frames >= 1
    d = rc.default_motion_load_def(scale=0.5, contact={"min_frames": 5})
    assert d.scale == 0.5 and d.contact.min_frames == 5
    assert d.struct_size == ctypes_size("rc_motion_load_def")


def ctypes_size(name):
    import ctypes

    return ctypes.sizeof(N.STRUCTS[name])


def test_synthetic_skeleton_information(skeleton):
    m = skeleton
    assert m.valid and m.frame_count == 1 and m.joint_count == 19
    assert m.frame_time == pytest.approx(1 / 60, rel=1e-5)
    assert m.duration == pytest.approx(m.frame_count * m.frame_time, rel=1e-5)
    assert m.channel_count == 6 + 3 * 18
    assert m.skeleton_convention == rc.SKELETON_UNITY
    assert m.has_reference_frame is False
    assert m.joint_name(0) == "Hips" and m.joint_names[1] == "Spine"
    assert m.find_joint("hips") == 0 and m.find_joint("ns:LeftFoot") == m.find_joint("LeftFoot")
    assert m.joint_parent(0) == -1 and m.joint_parent(1) == 0
    assert m.joint_offset(1)[1] > 0
    types, first = m.joint_channels(0)
    assert types[:3] == [rc.CHANNEL_XPOSITION, rc.CHANNEL_YPOSITION, rc.CHANNEL_ZPOSITION] and first == 0
    assert m.joint_channels(1) == ([rc.CHANNEL_ZROTATION, rc.CHANNEL_XROTATION, rc.CHANNEL_YROTATION], 6)
    assert len(m.frame(0)) == m.channel_count
    assert m.is_mapped() == (True, "")
    assert m.body_joint(rc.BODY_L_FOOT) == m.find_joint("LeftFoot")
    assert m.body_joint(rc.MOTION_SLOT_NECK) == m.find_joint("Neck")
    # the synthetic skeleton fits back to the proportions it was made from
    props, height = m.fit_proportions()
    want = rc.resolve_proportions().to_dict()
    for k, v in props.to_dict().items():
        assert v == pytest.approx(want[k], rel=2e-3, abs=1e-4), k
    assert height == pytest.approx(rc.default_character_def().height, rel=1e-3)
    assert "Motion(" in repr(m)


def test_bind_pose_retargets_to_identity(skeleton):
    m = skeleton
    m.set_target(rc.default_character_def().height)
    pose, err = m.sample_pose(0.0, with_error=True)
    for q in pose.raw.joint_rotations:
        assert list(q) == pytest.approx([0, 0, 0, 1], abs=1e-5)
    assert pose.raw.root_position[1] == pytest.approx(rc.Pose.bind().raw.root_position[1], abs=1e-3)
    assert err.max_error < 1e-4 and 0 <= err.worst_joint < rc.JOINT_COUNT
    m.set_target()  # back to the fitted ragdoll
    m.set_target(1.6, rc.resolve_proportions(height=1.6))
    rot, trans = m.sample_joints(0.0, rc.LOOP_WRAP)
    assert len(rot) == m.joint_count and len(trans[0]) == 3
    poses, errors = m.poses(with_errors=True)
    assert len(poses) == len(errors) == 1
    assert len(m.poses()) == 1


def test_contacts(skeleton):
    m = skeleton
    m.detect_contacts()
    m.detect_contacts(height_on=0.05, height_off=0.08)
    assert m.contacts(0) == [rc.CONTACT_ON, rc.CONTACT_ON]
    m.set_contacts(0, (rc.CONTACT_OFF, rc.CONTACT_UNKNOWN))
    assert m.contacts(0) == [rc.CONTACT_OFF, rc.CONTACT_UNKNOWN]


def test_mapping_changes(skeleton):
    m = skeleton
    m.map_body(rc.BODY_HEAD, "Chest")
    assert m.skeleton_convention == rc.SKELETON_CUSTOM
    ok, reason = m.is_mapped()
    assert not ok and "head" in reason  # chest and head on one joint
    with pytest.raises(rc.ReactCError) as e:
        m.sample_pose(0.0)
    assert e.value.code == rc.ERR_WRONG_STATE
    m.map_body(rc.BODY_HEAD, "Head")
    assert m.is_mapped()[0]
    m.map_body(rc.MOTION_SLOT_LEFT_HAND, None)
    assert m.body_joint(rc.MOTION_SLOT_LEFT_HAND) == -1
    with pytest.raises(rc.ReactCError) as e:
        m.map_body(rc.BODY_HEAD, "Tail")
    assert e.value.code == rc.ERR_UNKNOWN_NAME


def test_record_a_simulation_and_save(skeleton, tmp_path):
    rec = rc.Motion.recording(skeleton, 1 / 60)
    assert rec.frame_count == 0
    with rc.World() as w:
        ch = w.add_character()
        ch.apply_force("belly", (0, 0, 400.0), 0.1)
        for _ in range(20):
            w.step(1 / 60)
            rec.append_pose(ch.get_pose())
        rot, root = rec.pose_to_joints(ch.get_pose())
        assert len(rot) == rec.joint_count and len(root) == 3
        channels = rec.pose_to_channels(ch.get_pose())
        assert len(channels) == rec.channel_count
        rec.append_frame(channels)
    assert rec.frame_count == 21
    path = tmp_path / "rec.bvh"
    rec.save(path)
    text = path.read_text()
    assert text.startswith("HIERARCHY") and "Frames: 21" in text
    assert rec.to_text() == text
    again = rc.Motion.load(path)
    assert again.frame_count == 21 and list(again.frame(20)) == pytest.approx(list(rec.frame(20)), abs=1e-4)
    again.drop_frames(0, 1)
    assert again.frame_count == 20
    again.close()
    rec.close()
    assert not rec.valid


def test_motion_errors(skeleton, tmp_path):
    with pytest.raises(rc.ReactCError) as e:
        rc.Motion.load(tmp_path / "missing.bvh")
    assert e.value.code == rc.ERR_IO
    with pytest.raises(rc.ReactCError) as e:
        rc.Motion.from_text("HIERARCHY\nROOT Hips\n{\n")
    assert e.value.code == rc.ERR_PARSE
    with pytest.raises(rc.ReactCError) as e:
        rc.Motion.from_text(rc.humanoid_skeleton_bvh(), scale=float("nan"))
    assert e.value.code in (rc.ERR_NOT_FINITE, rc.ERR_INVALID_ARGUMENT)
    h = N.rc_motion_id()
    with pytest.raises(rc.ReactCError) as e:
        N.rc_motion_load_bvh_memory(None, 10, None, byref(h))
    assert e.value.code == rc.ERR_NULL_ARGUMENT
    with pytest.raises(rc.ReactCError) as e:
        N.rc_motion_load_bvh(None, None, byref(h))
    assert e.value.code == rc.ERR_NULL_ARGUMENT
    with pytest.raises(rc.ReactCError) as e:
        skeleton.frame(5)
    assert e.value.code == rc.ERR_INVALID_ARGUMENT
    with pytest.raises(rc.ReactCError) as e:
        skeleton.sample_pose(float("nan"))
    assert e.value.code == rc.ERR_NOT_FINITE
    with pytest.raises(rc.ReactCError) as e:
        N.rc_motion_save_bvh_memory(skeleton.id, 1.0, None, 5, byref(c_int32()))
    assert e.value.code == rc.ERR_NULL_ARGUMENT
    n = c_int32(0)
    with pytest.raises(rc.ReactCError) as e:
        N.rc_motion_save_bvh_memory(skeleton.id, 1.0, (N.ctypes.c_char * 8)(), 8, byref(n))
    assert e.value.code == rc.ERR_BUFFER_TOO_SMALL and n.value > 8
    rec = rc.Motion.recording(skeleton, 1 / 60)
    with pytest.raises(rc.ReactCError) as e:
        rec.append_frame([0.0] * 3)
    assert e.value.code == rc.ERR_INVALID_ARGUMENT
    rec.close()
    skeleton.close()
    with pytest.raises(rc.ReactCError) as e:
        _ = skeleton.frame_count
    assert e.value.code == rc.ERR_INVALID_HANDLE
    with pytest.raises(rc.ReactCError) as e:
        N.rc_motion_destroy(skeleton.id)
    assert e.value.code == rc.ERR_INVALID_HANDLE


def test_cmu_walk_drives_a_character():
    with rc.Motion.load(CMU / "35_01.bvh", scale=CMU_SCALE) as m:
        assert m.skeleton_convention == rc.SKELETON_CMU
        if m.has_reference_frame:
            m.drop_frames(0, 1)
        assert m.is_mapped()[0]
        props, height = m.fit_proportions()
        with rc.World() as w:
            ch = w.add_character(height=height, proportions=props.to_dict())
            t = 0.0
            z0 = m.sample_pose(0.0).raw.root_position[2]
            for _ in range(30):
                pose = m.sample_pose(t, rc.LOOP_ADVANCE)
                ch.set_target_pose(pose)
                w.step(1 / 60)
                t += 1 / 60
            assert ch.phase == rc.PHASE_KINEMATIC
            assert ch.get_pose().raw.root_position[2] > z0 + 0.3  # it walks along +Z
