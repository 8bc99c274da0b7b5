"""``placard-discovery train detector|verifier|segmenter``.

Each model's training lives in its own module with ``add_arguments(parser)`` and
``main(args) -> int``; it is imported only when its command runs (torch is heavy).
"""

from __future__ import annotations

import importlib

# command -> (module, help)
MODELS = {
    "detector": ("placard_discovery.training.detector",
                 "train the YOLOv2-style placard detector -> models/detector.pt"),
    "verifier": ("placard_discovery.training.verifier",
                 "train the detector's second-look verifier on its proposals -> models/verifier.pt"),
    "segmenter": ("placard_discovery.training.segmenter",
                  "train the FCN placard segmenter -> models/segmenter.pt"),
}


def register(subparsers) -> None:
    for name, (module_name, help_text) in MODELS.items():
        p = subparsers.add_parser(name, help=help_text, description=help_text)
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as e:
            if e.name != module_name:
                raise
            p.set_defaults(func=lambda args, n=name: _missing(n))
            continue
        module.add_arguments(p)
        p.set_defaults(func=module.main)


def _missing(name: str) -> int:
    import sys
    print(f"placard-discovery train {name}: not available in this version yet", file=sys.stderr)
    return 2
