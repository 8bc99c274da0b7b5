"""Every figure names what produced it: revision, model hashes, command (evaluation.provenance)."""

import hashlib
import json

from placard_discovery.evaluation.provenance import (describe, file_sha256, git_state, model_paths,
                                                     provenance)
from placard_discovery.paths import SOURCE_ROOT


def test_provenance_names_the_revision_the_models_and_the_command():
    p = provenance(model_paths(), command=["placard-discovery", "run", "--seed", "0"])
    assert set(p) >= {"git_revision", "git_dirty", "models", "created", "command"}
    assert p["command"] == ["placard-discovery", "run", "--seed", "0"]
    assert set(p["models"]) == {"detector.pt", "verifier.pt", "segmenter.pt"}
    want = hashlib.sha256((SOURCE_ROOT / "models" / "detector.pt").read_bytes()).hexdigest()
    assert p["models"]["detector.pt"] == want
    assert p["model_paths"]["segmenter.pt"] == "models/segmenter.pt"
    if (SOURCE_ROOT / ".git").exists():
        assert len(p["git_revision"]) == 40 and isinstance(p["git_dirty"], bool)
    assert "T" in p["created"] and p["created"].endswith("+00:00")
    json.dumps(p)                                        # plain JSON
    assert describe(p).startswith("revision ") and "detector.pt " + want[:12] in describe(p)


def test_only_the_models_a_run_uses(tmp_path):
    assert set(model_paths(verifier="none", use_segmenter=False)) == {"detector.pt"}
    assert set(model_paths(verifier=None)) == {"detector.pt", "segmenter.pt"}
    assert set(model_paths(use_detector=False)) == {"segmenter.pt"}     # oracle boxes
    w = tmp_path / "mine.pt"
    w.write_bytes(b"weights")
    m = model_paths(detector=w, verifier=w, use_segmenter=False)
    p = provenance(m)
    assert p["models"]["detector.pt"] == hashlib.sha256(b"weights").hexdigest() == p["models"]["verifier.pt"]
    assert p["model_paths"]["detector.pt"] == str(w)
    assert file_sha256(tmp_path / "missing.pt") is None and file_sha256(None) is None


def test_not_a_git_checkout_gives_null(tmp_path):
    assert git_state(tmp_path) == (None, None)
    p = provenance({}, root=tmp_path)
    assert p["git_revision"] is None and p["git_dirty"] is None and p["models"] == {}
    assert describe(p).startswith("revision: not a git checkout")
    assert describe(None) == "revision: not recorded"


def test_bench_json_carries_the_provenance(tmp_path):
    from placard_discovery.benchmark import write_json
    out = tmp_path / "b" / "x.json"
    write_json(str(out), {"ms": 1.0, "_meta": {"bench": "x"}}, models=model_paths(use_detector=False))
    doc = json.loads(out.read_text())
    assert doc["ms"] == 1.0 and doc["_meta"]["bench"] == "x"
    assert set(doc["provenance"]["models"]) == {"segmenter.pt"} and "git_revision" in doc["provenance"]


def test_the_revision_read_at_the_start_is_the_one_recorded():
    """A run records the code it loaded: the (revision, dirty) read when it started."""
    p = provenance({}, git=("0" * 40, True))
    assert p["git_revision"] == "0" * 40 and p["git_dirty"] is True
