"""The ``placard-discovery`` command.

Sub-command groups are filled by the sub-packages: each group names a module with a
``register(subparsers)`` function that adds its commands (each command's parser gets a
``func(args) -> int`` default). Groups import lazily, so ``--help`` and light commands
never load torch or MuJoCo. Benchmarks are the files ``bench/<name>.py`` (see
``placard_discovery.benchmark``).
"""

from __future__ import annotations

import argparse
import importlib
import sys
from typing import Dict, List, Optional, Tuple

from placard_discovery import __version__

# group -> (module with register(subparsers), one-line help)
GROUPS: Dict[str, Tuple[str, str]] = {
    "world": ("placard_discovery.world.commands", "import, generate, check and draw worlds"),
    "sim": ("placard_discovery.sim.commands", "render frames from the MuJoCo simulator"),
    "bench": ("placard_discovery.benchmark", "run a benchmark of bench/ and write its JSON"),
    "train": ("placard_discovery.training.commands", "train the detector, its verifier or the segmenter"),
    "run": ("placard_discovery.discovery.commands", "run one discovery trial (ife, wd, fe)"),
    "goto": ("placard_discovery.discovery.goto_commands",
             "drive the simulated robot to a registered placard on a run's map"),
    "evaluate": ("placard_discovery.evaluation.commands", "run trials and write the paper's tables"),
    "trajectory": ("placard_discovery.evaluation.tum",
                   "a run's true and estimated trajectory as TUM files, and evo's APE of them"),
    "test-table": ("placard_discovery.evaluation.test_table",
                   "IFE and FE on every test world, from frozen code: the release's table"),
}


class UsageError(Exception):
    """Bad command-line input: printed without a traceback, exit status 2."""


def _load_group(name: str):
    module_name = GROUPS[name][0]
    try:
        return importlib.import_module(module_name)
    except ModuleNotFoundError as e:
        if e.name and module_name.startswith(e.name):
            return None  # the group's module does not exist yet
        raise


def build_parser(group: Optional[str] = None) -> argparse.ArgumentParser:
    """The argument parser; only ``group``'s commands are loaded (None: none)."""
    parser = argparse.ArgumentParser(
        prog="placard-discovery",
        description="Find, localize and read door placards while exploring a building "
                    "(Interruptable Frontier Exploration and Wall-Scanning Discovery).")
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="group", metavar="GROUP")
    for name, (_, help_text) in GROUPS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        if name != group:
            continue
        module = _load_group(name)
        if module is None:
            p.set_defaults(func=lambda args, n=name: _not_available(n))
        elif hasattr(module, "register_group"):
            module.register_group(p)  # a group that is itself one command (run)
        else:
            module.register(p.add_subparsers(dest="command", metavar="COMMAND"))
    return parser


def _not_available(name: str) -> int:
    print(f"placard-discovery {name}: this group has no commands in this version yet.",
          file=sys.stderr)
    return 2


def main(argv: Optional[List[str]] = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    group = next((a for a in argv if not a.startswith("-")), None)
    parser = build_parser(group if group in GROUPS else None)
    args = parser.parse_args(argv)
    func = getattr(args, "func", None)
    if func is None:
        # A group without a command: show what it offers.
        parser.parse_args(argv + ["--help"])
        return 2
    try:
        return int(func(args) or 0)
    except UsageError as e:
        print(f"placard-discovery: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    # `python3 -m placard_discovery.cli` runs this file as __main__: call the module's own
    # main so that the groups' UsageError is the class main() catches.
    from placard_discovery.cli import main as package_main
    sys.exit(package_main())
