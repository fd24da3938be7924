"""What a SUMO world's sensor sees of SUMO's road users (adapters/sumo_users.py), without SUMO."""

import numpy as np

from aif_traffic.adapters.sumo_users import vehicle_kind, visible


def test_a_car_behind_a_bus_is_hidden_and_one_beside_it_is_seen():
    eye = np.array([0.0, 0.0])
    boxes = np.array([[20.0, -3.0, 12.0, 2.5, 0.0],   # a bus at the kerb ahead
                      [35.0, -3.5, 4.5, 1.8, 0.0],    # a car right behind it, in its shadow
                      [30.0, 3.2, 4.5, 1.8, 0.0]])    # a car in the next lane to the left
    assert visible(eye, boxes).tolist() == [True, False, True]
    assert visible(eye, boxes[1:]).tolist() == [True, True]  # without the bus nothing hides it
    assert visible(eye, np.zeros((0, 5))).shape == (0,)


def test_sumo_vehicle_classes_map_to_road_user_kinds():
    assert [vehicle_kind(c) for c in ("bus", "coach", "truck", "bicycle", "passenger", "taxi")] == \
        ["bus", "bus", "truck", "bicycle", "car", "car"]
