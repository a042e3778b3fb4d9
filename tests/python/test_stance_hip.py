"""rc_params.stance_hip_balance through the Python binding: appended at the end of rc_params, 0 by
default (the paper's drives), 0 or 1 (anything else refused with the field's name, the params left
as they were), a round trip through set_params."""
import ctypes

import pytest

import react_c as rc
from react_c import _native as N


def test_layout_and_default():
    assert N.rc_params.stance_hip_balance.offset == ctypes.sizeof(N.rc_params) - 4
    assert N.rc_params.stance_hip_balance.offset == rc.struct_offset("rc_params", "stance_hip_balance")
    assert ctypes.sizeof(N.rc_params) == rc.struct_size("rc_params")
    assert N.rc_default_params().stance_hip_balance == 0
    assert rc.default_character_def().params.stance_hip_balance == 0


def test_round_trip_and_refusal():
    with rc.World() as w:
        ch = w.add_character()
        assert ch.params.stance_hip_balance == 0
        ch.set_params(stance_hip_balance=1)
        assert ch.params.stance_hip_balance == 1
        before = bytes(ch.get_params())
        for bad in (2, -1):
            with pytest.raises(rc.ReactCError) as e:
                ch.set_params(stance_hip_balance=bad)
            assert e.value.code == rc.ERR_INVALID_ARGUMENT
            assert "stance_hip_balance" in str(e.value)
        assert bytes(ch.get_params()) == before
