"""scripts/skeleton_figure.py's checks as tests: the README's joint axes and signs hold in the
library (so the figure, docs/figures/skeleton.png, tells the truth), a reversed axis is caught,
and the pivots it finds are the humanoid's joints."""
import sys

import numpy as np
import pytest

import react_c as rc

from conftest import REPO

sys.path.insert(0, str(REPO / "scripts"))
import skeleton_figure as sf  # noqa: E402

HEIGHT = 1.75


@pytest.fixture(scope="module")
def bind():
    return sf.bind_bodies(HEIGHT)


@pytest.fixture(scope="module")
def pivots(bind):
    return sf.joint_pivots(HEIGHT, bind[0])


def test_the_readmes_joint_axes_and_signs_hold_in_the_library():
    assert sf.check_axes(HEIGHT) > 1000


def test_a_reversed_axis_is_caught(monkeypatch):
    monkeypatch.setitem(sf.AXES, "left_knee", (sf.NX, None))
    monkeypatch.setitem(sf.AXES, "right_hip", (sf.X, sf.NZ))
    _, problems = sf.check_axis_signs(HEIGHT)
    assert any(p.startswith("left_knee") for p in problems) and any(p.startswith("right_hip") for p in problems)


def test_pivots_are_the_joints_of_the_proportions(pivots):
    p = rc.resolve_proportions(height=HEIGHT)
    hip, knee = p.pelvis_height, p.pelvis_height - p.thigh
    waist = p.pelvis_height + p.pelvis_depth
    neck = waist + p.abdomen + p.chest
    shoulder = neck - p.shoulder_drop
    want = {
        "waist": (0, waist), "back": (0, waist + p.abdomen), "neck": (0, neck),
        "left_shoulder": (p.shoulder_width / 2, shoulder), "left_elbow": (p.shoulder_width / 2, shoulder - p.upper_arm),
        "right_shoulder": (-p.shoulder_width / 2, shoulder), "right_elbow": (-p.shoulder_width / 2, shoulder - p.upper_arm),
        "left_hip": (p.hip_width / 2, hip), "left_knee": (p.hip_width / 2, knee), "left_ankle": (p.hip_width / 2, knee - p.shin),
        "right_hip": (-p.hip_width / 2, hip), "right_knee": (-p.hip_width / 2, knee), "right_ankle": (-p.hip_width / 2, knee - p.shin),
    }
    for j in range(rc.JOINT_COUNT):
        x, y = want[rc.joint_name(j)]
        assert pivots[j] == pytest.approx(np.array([x, y, 0.0]), abs=2e-3), rc.joint_name(j)
