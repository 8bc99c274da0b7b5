"""Semantic map: fusion, voting, lookup and atomic persistence."""

import os

import numpy as np
import pytest
import yaml

from placard_discovery.discovery.semantic_map import (
    Observation, SemanticMap, SemanticMapError, quaternion_from_normal)


def obs(text, conf, x, y, nx=0.0, ny=-1.0, stamp=0.0):
    return Observation(text=text, confidence=conf, position=[x, y, 1.5], normal=[nx, ny, 0.0],
                       stamp=stamp)


def test_fuses_nearby_observations_and_votes_by_confidence(tmp_path):
    m = SemanticMap(path=str(tmp_path / "map.yaml"))
    a = m.add(obs("3.414B", 0.9, 1.00, 2.00, stamp=1.0))
    b = m.add(obs("3.4148", 0.4, 1.10, 2.00, stamp=2.0))
    c = m.add(obs("3.414B", 0.8, 1.05, 2.05, stamp=3.0))
    assert a is b is c and len(m) == 1
    assert a.text == "3.414B"
    assert a.text_confidence == pytest.approx(1.7 / 2.1)
    # confidence-weighted mean position
    assert a.position[0] == pytest.approx((0.9 * 1.0 + 0.4 * 1.1 + 0.8 * 1.05) / 2.1)
    assert (a.first_seen, a.last_seen) == (1.0, 3.0)


def test_far_or_opposite_facing_observations_are_separate_placards():
    m = SemanticMap(merge_radius_m=0.3)
    m.add(obs("3.404", 0.9, 0.0, 0.0))
    m.add(obs("3.406", 0.9, 0.5, 0.0))                # 0.5 m away
    m.add(obs("3.405", 0.9, 0.0, 0.05, ny=1.0))       # other side of a thin wall
    assert len(m) == 3
    assert m.find("3.406").position[0] == pytest.approx(0.5)
    assert m.find(" 3.405 ") is not None
    assert m.find("9.999") is None


def test_every_change_is_persisted_and_reloads(tmp_path):
    path = tmp_path / "sub" / "semantic_map.yaml"
    m = SemanticMap(path=str(path))
    m.add(obs("2.104", 0.7, 3.0, 4.0))
    m.add(obs("2.106", 0.6, 6.0, 4.0))
    doc = yaml.safe_load(path.read_text())
    assert doc["format_version"] == 1 and len(doc["placards"]) == 2
    assert not [f for f in os.listdir(path.parent) if f.startswith(".tmp-")]
    again = SemanticMap.open(str(path), resume=True)
    assert [p.text for p in again.placards] == ["2.104", "2.106"]
    assert np.allclose(again.placards[1].position, [6.0, 4.0, 1.5])
    # ids keep counting after a resume
    assert again.add(obs("2.108", 0.9, 9.0, 4.0)).id == "placard_2"
    fresh = SemanticMap.open(str(path), resume=False)
    assert len(fresh) == 0


def test_bad_file_names_the_field(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("format_version: 1\nplacards:\n  - id: p\n    observations:\n"
                    "      - {text: x, position: [0, 0, 0], normal: [1, 0, 0]}\n")
    with pytest.raises(SemanticMapError, match=r"placards\[0\]\.observations\[0\]"):
        SemanticMap.load(str(path))
    path.write_text("format_version: 7\n")
    with pytest.raises(SemanticMapError, match="format_version"):
        SemanticMap.load(str(path))
    # a YAML tag safe_load must not construct, and text that is not YAML: the file and why
    path.write_text("format_version: 1\nplacards: !!python/object/apply:os.system ['true']\n")
    with pytest.raises(SemanticMapError, match=r"bad\.yaml: not a semantic map: .*line 2"):
        SemanticMap.load(str(path))
    path.write_text("placards: [unclosed\n")
    with pytest.raises(SemanticMapError, match="not a semantic map"):
        SemanticMap.load(str(path))


def test_a_fresh_map_keeps_the_previous_file(tmp_path):
    path = tmp_path / "semantic_map.yaml"
    SemanticMap(path=str(path)).add(obs("2.104", 0.7, 3.0, 4.0))
    fresh = SemanticMap.open(str(path), keep_previous=True)
    assert len(fresh) == 0 and not path.exists()
    kept = [f for f in os.listdir(tmp_path) if f.startswith("semantic_map.yaml.previous-")]
    assert len(kept) == 1
    assert [p.text for p in SemanticMap.load(str(tmp_path / kept[0])).placards] == ["2.104"]
    fresh.add(obs("2.106", 0.6, 6.0, 4.0))
    SemanticMap.open(str(path), keep_previous=True)          # a second fresh start: two kept
    assert len([f for f in os.listdir(tmp_path) if ".previous-" in f]) == 2


def test_quaternion_puts_z_on_the_normal_and_y_up():
    for n in ([0, -1, 0], [1, 0, 0], [np.sqrt(0.5), np.sqrt(0.5), 0]):
        x, y, z, w = quaternion_from_normal(n)
        R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        assert np.allclose(R[:, 2], n) and np.allclose(R[:, 1], [0, 0, 1], atol=1e-9)
        assert np.isclose(np.linalg.det(R), 1.0)


def test_invalid_observation_is_rejected():
    with pytest.raises(ValueError):
        obs("x", 1.0, float("nan"), 0.0)
    with pytest.raises(ValueError):
        Observation(text="x", confidence=1.0, position=[0, 0, 0], normal=[0, 0, 0])


def test_the_floor_prior_votes_another_floors_reading_for_this_floors_room():
    from placard_discovery.discovery.semantic_map import FLOOR_PRIOR_WEIGHT
    normal = [0.0, -1.0, 0.0]
    smap = SemanticMap(floor="4")
    p = smap.add(Observation(text="1.414B", confidence=0.9, position=[1.0, 2.0, 1.5], normal=normal))
    assert p.text == "4.414B" and p.observations[0].text == "1.414B"   # what was read is kept
    assert p.text_confidence == pytest.approx(FLOOR_PRIOR_WEIGHT)
    smap.add(Observation(text="4.414B", confidence=0.6, position=[1.0, 2.0, 1.5], normal=normal))
    assert p.text == "4.414B" and smap.find("4.414B") is p
    # without the prior the misread wins; a reading of this floor is never changed
    plain = SemanticMap()
    q = plain.add(Observation(text="1.414B", confidence=0.9, position=[0.0, 0.0, 1.5], normal=normal))
    plain.add(Observation(text="4.414B", confidence=0.6, position=[0.0, 0.0, 1.5], normal=normal))
    assert q.text == "1.414B"
    assert SemanticMap(floor="4").add(Observation(text="EXIT", confidence=0.5, position=[0, 0, 1.5],
                                                  normal=normal)).text == "EXIT"
    with pytest.raises(ValueError):
        SemanticMap(floor="4.1")
