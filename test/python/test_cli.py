"""The placard-discovery command: help, groups, exit codes."""

import subprocess
import sys


from placard_discovery import cli


def run(*args):
    return subprocess.run([sys.executable, "-m", "placard_discovery.cli", *args],
                          capture_output=True, text=True, timeout=120)


def test_help_lists_every_group():
    r = run("--help")
    assert r.returncode == 0
    for group in ("world", "sim", "bench", "train", "run", "evaluate"):
        assert group in r.stdout


def test_unknown_group_is_a_usage_error():
    r = run("no-such-group")
    assert r.returncode == 2 and "invalid choice" in r.stderr


def test_usage_error_exit_status(monkeypatch, capsys):
    def boom(args):
        raise cli.UsageError("world file: field 'walls' is missing")

    parser = cli.build_parser()
    monkeypatch.setattr(cli, "build_parser", lambda group=None: parser)
    parser.set_defaults(func=boom)
    assert cli.main([]) == 2
    assert "field 'walls'" in capsys.readouterr().err


def test_run_resume_on_a_bad_semantic_map_names_the_file(tmp_path):
    (tmp_path / "semantic_map.yaml").write_text(
        "format_version: 1\nplacards: !!python/object/apply:os.system ['true']\n")
    r = run("run", "--world", "office_small", "--out", str(tmp_path), "--resume",
            "--time-limit", "1", "--no-progress")
    assert r.returncode == 2, r.stderr
    assert "semantic_map.yaml: not a semantic map" in r.stderr and "Traceback" not in r.stderr


def test_the_package_keeps_numpy_to_one_blas_thread_unless_told():
    import os
    code = "import placard_discovery, os; print(os.environ.get('OPENBLAS_NUM_THREADS'))"
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=60)
    assert r.stdout.strip() == "1", r.stderr
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=dict(env, OPENBLAS_NUM_THREADS="3"), timeout=60)
    assert r.stdout.strip() == "3"
