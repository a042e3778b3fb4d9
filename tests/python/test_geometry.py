"""World geometry through the Python binding: shapes hold a ragdoll over a hole, raycasts hit at
analytic distances, a moving kinematic shape starts a reaction, layers, bad input, removal,
contact events."""
import ctypes
import math

import pytest

import react_c as rc
from react_c import _native as N

BOX_V = [(-2, -0.5, -2), (2, -0.5, -2), (2, 0.5, -2), (-2, 0.5, -2), (-2, -0.5, 2), (2, -0.5, 2), (2, 0.5, 2), (-2, 0.5, 2)]
BOX_T = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
         (3, 7, 6), (3, 6, 2), (0, 4, 7), (0, 7, 3), (1, 2, 6), (1, 6, 5)]


def shape_kwargs(kind):
    if kind == rc.SHAPE_BOX:
        return dict(half_extents=(2, 0.5, 2), position=(0, -0.5, 0))
    if kind == rc.SHAPE_SPHERE:
        return dict(type=kind, radius=20, position=(0, -20, 0))
    if kind == rc.SHAPE_CAPSULE:
        s = math.sqrt(0.5)
        return dict(type=kind, radius=4, half_height=2, position=(0, -4, 0), rotation=(0, 0, s, s))
    if kind == rc.SHAPE_PLANE:
        return dict(type=kind)
    if kind == rc.SHAPE_HEIGHTFIELD:
        return dict(type=kind, heights=[[0.0] * 9 for _ in range(9)], cell_size_x=0.5, cell_size_z=0.5)
    return dict(type=kind, vertices=BOX_V, indices=BOX_T, position=(0, -0.5, 0))


@pytest.mark.parametrize("kind", [rc.SHAPE_BOX, rc.SHAPE_CAPSULE, rc.SHAPE_SPHERE, rc.SHAPE_PLANE,
                                  rc.SHAPE_HEIGHTFIELD, rc.SHAPE_MESH])
def test_each_shape_holds_a_ragdoll(kind):
    with rc.World(ground_enabled=0) as w:
        shape = w.add_shape(**shape_kwargs(kind))
        assert shape.valid and w.shape_count == 1
        ch = w.add_character()
        ch.activate(go_limp=True)
        for _ in range(150):
            w.step(1 / 60)
        ps = [[float(v) for v in p] for p in ch.body_transforms().positions]
        ys = [p[1] for p in ps]
        if kind in (rc.SHAPE_SPHERE, rc.SHAPE_CAPSULE):
            # their tops fall away from the middle: no body centre inside the shape by more than a
            # limb's half thickness, whichever way the ragdoll fell (the capsule lies along x)
            kw = shape_kwargs(kind)
            for p in ps:
                ax = max(0.0, abs(p[0]) - kw["half_height"]) if kind == rc.SHAPE_CAPSULE else p[0]
                dist = math.sqrt(ax * ax + (p[1] - kw["position"][1]) ** 2 + p[2] ** 2)
                assert kw["radius"] - dist < 0.03, ps
        else:
            assert min(ys) > -0.08, ys
        assert max(ys) < 0.6, ys
        assert ch.state.ground_contacts != 0
    assert not shape.valid  # closing the world frees its shapes


def test_raycast_hits_at_analytic_distance():
    with rc.World(ground_enabled=0) as w:
        box = w.add_shape(half_extents=(1, 1, 1), position=(0, 1, 0))
        ball = w.add_shape(type=rc.SHAPE_SPHERE, radius=0.5, position=(10, 0.5, 0))
        hf = w.add_shape(type=rc.SHAPE_HEIGHTFIELD, heights=[[0.1 * ix for ix in range(5)] for _ in range(5)],
                         position=(20, 0, 0))
        mesh = w.add_shape(type=rc.SHAPE_MESH, vertices=BOX_V, indices=BOX_T, position=(30, 0, 0))
        layer2 = w.add_shape(position=(40, 0.5, 0), layer=2)
        for shape, x, top in ((box, 0.0, 2.0), (ball, 10.0, 1.0), (hf, 20.5, 0.25), (mesh, 30.0, 0.5), (layer2, 40.0, 1.0)):
            hit = w.raycast((x, 5, 0), (0, -2, 0), 10)  # direction normalised
            assert hit is not None
            assert hit.shape == shape.id
            assert abs(hit.distance - (5 - top)) < 2e-3
            assert abs(hit.position[1] - top) < 2e-3
            assert hit.normal[1] > 0.97
            assert hit.body == -1 and not hit.character
        assert w.raycast((40, 5, 0), (0, -1, 0), 10, layer_mask=rc.LAYER_DEFAULT) is None
        assert w.raycast((0, 5, 0), (0, -1, 0), 2.0) is None  # too short
        side = w.raycast((-5, 1, 0), (1, 0, 0), 10)
        assert side.shape == box.id and abs(side.distance - 4) < 1e-3 and side.normal[0] < -0.99
        ch = w.add_character(position=(60, 0, 0))
        hit = w.raycast((60, 1.0, 5), (0, 0, -1), 10)
        assert hit is not None and hit.character == ch.id and 0 <= hit.body < rc.BODY_COUNT
        assert not hit.shape
        assert w.raycast((60, 1.0, 5), (0, 0, -1), 10, layer_mask=~rc.LAYER_CHARACTERS) is None
    with rc.World() as w:  # the ground plane: shape and character null
        hit = w.raycast((0, 3, 0), (0, -1, 0), 10, layer_mask=rc.LAYER_DEFAULT)
        assert hit is not None and abs(hit.distance - 3) < 1e-4 and not hit.shape and hit.body == -1


def test_moving_kinematic_shape_starts_a_reaction():
    with rc.World() as w:
        ch = w.add_character()
        block = w.add_shape(kinematic=1, half_extents=(0.3, 0.2, 0.2), position=(0, 1.25, -0.6))
        z = -0.6
        reacted = None
        for frame in range(60):
            block.set_transform((0, 1.25, z), (0, 0, 0, 1), linear_velocity=(0, 0, 1.5), angular_velocity=(0, 0, 0))
            w.step(1 / 60)
            z += 1.5 / 60
            assert abs(block.transform.position[2] - z) < 1e-3
            if reacted is None and ch.state.phase != rc.Phase.KINEMATIC:
                reacted = frame
        assert reacted is not None and reacted < 30


def test_static_shape_does_not_push():
    with rc.World() as w:
        ch = w.add_character()
        w.add_shape(half_extents=(0.3, 0.1, 0.3), position=(0, 0.3, 0))  # through the shins
        for _ in range(60):
            w.step(1 / 60)
        assert ch.state.phase == rc.Phase.KINEMATIC


def test_layers_stop_collisions():
    with rc.World(ground_enabled=0, character_collide_mask=rc.LAYER_DEFAULT) as w:
        w.add_shape(half_extents=(2, 0.5, 2), position=(0, -0.5, 0), layer=4)
        ch = w.add_character()
        ch.activate(go_limp=True)
        for _ in range(90):
            w.step(1 / 60)
        assert float(ch.body_transforms().positions[0][1]) < -3


def raises(code, fn, *args, **kwargs):
    with pytest.raises(rc.ReactCError) as e:
        fn(*args, **kwargs)
    assert e.value.code == code, e.value
    assert e.value.message
    return e.value


def test_bad_input_is_refused_and_the_world_steps_on():
    with rc.World() as w:
        ch = w.add_character()
        nan, inf = float("nan"), float("inf")
        raises(rc.ERR_INVALID_ARGUMENT, w.add_shape, type=9)
        raises(rc.ERR_NOT_FINITE, w.add_shape, position=(0, nan, 0))
        raises(rc.ERR_INVALID_ARGUMENT, w.add_shape, rotation=(0, 0, 0, 0))
        raises(rc.ERR_INVALID_ARGUMENT, w.add_shape, rotation=(0, 0, 0, 3))
        raises(rc.ERR_INVALID_ARGUMENT, w.add_shape, friction=-1)
        raises(rc.ERR_NOT_FINITE, w.add_shape, friction=inf)
        raises(rc.ERR_INVALID_ARGUMENT, w.add_shape, half_extents=(1, 0, 1))
        raises(rc.ERR_INVALID_ARGUMENT, w.add_shape, layer=0)
        raises(rc.ERR_INVALID_ARGUMENT, w.add_shape, type=rc.SHAPE_SPHERE, radius=-1)
        raises(rc.ERR_INVALID_ARGUMENT, w.add_shape, type=rc.SHAPE_PLANE, kinematic=1)
        raises(rc.ERR_NULL_ARGUMENT, w.add_shape, type=rc.SHAPE_HEIGHTFIELD, count_x=3, count_z=3)
        raises(rc.ERR_NOT_FINITE, w.add_shape, type=rc.SHAPE_HEIGHTFIELD, heights=[[0, 0], [nan, 0]])
        raises(rc.ERR_INVALID_ARGUMENT, w.add_shape, type=rc.SHAPE_MESH, vertices=BOX_V, indices=[0, 1, 2, 3])
        raises(rc.ERR_INVALID_ARGUMENT, w.add_shape, type=rc.SHAPE_MESH, vertices=BOX_V, indices=[0, 1, 8])
        raises(rc.ERR_NOT_FINITE, w.add_shape, type=rc.SHAPE_MESH, vertices=[(0, 0, 0), (1, inf, 0), (0, 0, 1)],
               indices=[0, 1, 2])
        bad = rc.default_shape_def()
        bad.struct_size = 4
        raises(rc.ERR_BAD_DEF, w.add_shape, bad)
        raises(rc.ERR_NULL_ARGUMENT, N.rc_world_add_shape, w.id, None, None)
        s = w.add_shape(position=(3, 0.5, 0))
        raises(rc.ERR_WRONG_STATE, s.set_transform, (3, 0.5, 0), (0, 0, 0, 1), (1, 0, 0))  # static
        s.set_transform((3, 0.6, 0))
        assert abs(s.transform.position[1] - 0.6) < 1e-6
        raises(rc.ERR_NOT_FINITE, s.set_transform, (3, nan, 0))
        plane = w.add_shape(type=rc.SHAPE_PLANE, offset=-2)
        raises(rc.ERR_UNSUPPORTED, plane.set_transform, (0, 0, 0))
        raises(rc.ERR_INVALID_ARGUMENT, w.raycast, (0, 1, 0), (0, 0, 0))
        raises(rc.ERR_NOT_FINITE, w.raycast, (0, 1, 0), (0, -1, 0), nan)
        raises(rc.ERR_INVALID_ARGUMENT, w.raycast, (0, 1, 0), (0, -1, 0), 0)
        s.remove()
        assert not s.valid
        raises(rc.ERR_INVALID_HANDLE, s.remove)
        raises(rc.ERR_INVALID_HANDLE, s.set_transform, (0, 0, 0))
        with rc.World() as other:
            t = w.add_shape(position=(5, 0.5, 0))
            raises(rc.ERR_INVALID_HANDLE, N.rc_world_remove_shape, other.id, t.id)
            assert not N.rc_shape_is_valid(other.id, t.id)
        raises(rc.ERR_NOT_FINITE, rc.World, contact_event_impulse=nan)
        raises(rc.ERR_INVALID_ARGUMENT, rc.World, contact_event_impulse=-1)
        ch.activate(go_limp=False)
        for _ in range(30):
            w.step(1 / 60)
        assert w.shape_count == 2
        assert repr(t).startswith("Shape(")


def test_removing_a_shape_mid_simulation():
    with rc.World(ground_enabled=0) as w:
        floor = w.add_shape(type=rc.SHAPE_MESH, vertices=BOX_V, indices=BOX_T, position=(0, -0.5, 0))
        ch = w.add_character()
        ch.activate(go_limp=True)
        for _ in range(60):
            w.step(1 / 60)
        y0 = float(ch.body_transforms().positions[0][1])
        floor.remove()
        for _ in range(60):
            w.step(1 / 60)
        assert float(ch.body_transforms().positions[0][1]) < y0 - 2
        assert w.shape_count == 0


def test_contact_events():
    with rc.World(ground_enabled=0, contact_event_impulse=5.0) as w:
        floor = w.add_shape(half_extents=(2, 0.5, 2), position=(0, -0.5, 0))
        ch = w.add_character(position=(0, 1.0, 0))
        ch.activate(go_limp=True)
        seen = []
        for _ in range(90):
            w.step(1 / 60)
            events = w.contact_events()
            seen += events
            if len(events) > 1:
                count = ctypes.c_int32(0)
                buf = (N.rc_contact_event * 1)()
                raises(rc.ERR_BUFFER_TOO_SMALL, N.rc_world_get_contact_events, w.id, buf, 1, ctypes.byref(count))
                assert count.value == len(events)
        assert seen
        for e in seen:
            assert e.character == ch.id and e.other_shape == floor.id and not e.other_character
            assert e.other_body == -1 and 0 <= e.body < rc.BODY_COUNT
            assert e.impulse > 5.0 and e.normal[1] > 0.5
    with rc.World() as w:  # off by default
        ch = w.add_character()
        ch.activate(go_limp=True)
        for _ in range(60):
            w.step(1 / 60)
            assert w.contact_events() == []


def test_defaults_and_struct_sizes():
    d = rc.default_shape_def(radius=0.25)
    assert d.type == rc.SHAPE_BOX and d.radius == 0.25 and list(d.rotation) == [0, 0, 0, 1]
    assert d.layer == rc.LAYER_DEFAULT and d.collide_mask == 0xFFFFFFFF and d.friction == 1.0
    wd = rc.default_world_def()
    assert wd.character_collide_mask == 0x7FFFFFFF and wd.contact_event_impulse == 0.0
    assert rc.struct_size("rc_shape_def") == ctypes.sizeof(N.rc_shape_def)
