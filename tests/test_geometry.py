import numpy as np

from aif_traffic import geometry
from aif_traffic.geometry import Box

BUS = geometry.boxes_array([Box(30.0, -2.75, 12.0, 2.5)])


def test_line_of_sight_opens_at_the_bus_corner():
    # the segment (x, 0) -> (39, -2) clears the corner (36, -1.5) for x > 27
    site = np.array([39.0, -2.0])
    assert not geometry.line_of_sight(np.array([26.9, 0.0]), site, BUS)
    assert geometry.line_of_sight(np.array([27.1, 0.0]), site, BUS)


def test_moving_left_opens_the_view_earlier():
    site = np.array([39.0, -2.0])
    assert not geometry.line_of_sight(np.array([22.0, 0.0]), site, BUS)
    assert geometry.line_of_sight(np.array([22.0, 1.4]), site, BUS)


def test_mirrored_layout_is_mirrored():
    mirrored = geometry.boxes_array([Box(30.0, 2.75, 12.0, 2.5)])
    eyes = np.stack(np.meshgrid(np.linspace(0, 40, 41), np.linspace(-1.5, 1.5, 7)), axis=-1)
    a = geometry.line_of_sight(eyes, np.array([39.0, -2.0]), BUS)
    b = geometry.line_of_sight(eyes * [1, -1], np.array([39.0, 2.0]), mirrored)
    assert np.array_equal(a, b)
    assert a.any() and not a.all()


def test_rotated_box_blocks_along_its_own_axis():
    # a long thin box rotated by 90 degrees stands across the road
    wall = geometry.boxes_array([Box(10.0, 0.0, 6.0, 0.2, np.pi / 2)])
    assert not geometry.line_of_sight(np.array([0.0, 0.0]), np.array([20.0, 0.0]), wall)
    assert geometry.line_of_sight(np.array([0.0, 4.0]), np.array([20.0, 4.0]), wall)


def test_any_number_of_boxes_and_grazing():
    boxes = geometry.boxes_array([Box(10, 0, 2, 2), Box(20, 0, 2, 2)])
    start, end = np.array([0.0, 0.0]), np.array([30.0, 0.0])
    hits = geometry.segments_cross_boxes(start, end, boxes)
    assert hits.tolist() == [True, True]
    # a segment along an edge only touches the box: no crossing
    assert not geometry.segments_cross_boxes(np.array([0.0, 1.0]), np.array([30.0, 1.0]), boxes).any()
    assert geometry.line_of_sight(start, end, np.zeros((0, 5)))


def test_points_and_overlaps():
    assert geometry.points_in_boxes(np.array([[30.0, -2.0], [39.0, -2.0]]), BUS)[:, 0].tolist() == [True, False]
    hits = geometry.footprints_overlap_boxes(np.array([0.0, 30.0, 30.0]), np.array([0.0, -0.4, -0.55]), 5.0, 2.0, BUS)
    assert hits[:, 0].tolist() == [False, False, True]
    assert not geometry.footprints_overlap_boxes(30.0, -0.5, 5.0, 2.0, BUS)[0]  # edges touch only
    # a box rotated by 45 degrees: its corner pokes towards a footprint that its axis-aligned hull would hit
    diamond = geometry.boxes_array([Box(0.0, 0.0, 2.0, 2.0, np.pi / 4)])
    assert not geometry.footprints_overlap_boxes(1.6, 1.6, 1.0, 1.0, diamond)[0]
    assert geometry.footprints_overlap_boxes(1.0, 1.0, 1.0, 1.0, diamond)[0]
    corners = geometry.box_corners(BUS)[0]
    assert np.allclose(corners.min(axis=0), [24.0, -4.0]) and np.allclose(corners.max(axis=0), [36.0, -1.5])


def test_pedestrian_cleared_from_either_kerb():
    assert geometry.pedestrian_cleared(-2.0, 2.1, 1.5, 0.5)
    assert not geometry.pedestrian_cleared(-2.0, 1.9, 1.5, 0.5)
    assert geometry.pedestrian_cleared(2.0, -2.1, 1.5, 0.5)
