"""Where the package's data lives: worlds/, models/, config/ in the source tree or the
installed share folder."""

from __future__ import annotations

from pathlib import Path

SOURCE_ROOT = Path(__file__).resolve().parents[2]


def package_share() -> Path:
    """The package folder: the source tree when running from it (devel space), else the
    installed share/placard_discovery."""
    if (SOURCE_ROOT / "package.xml").is_file():
        return SOURCE_ROOT
    import rospkg  # only needed for an install-space layout
    return Path(rospkg.RosPack().get_path("placard_discovery"))


def data_path(*parts: str) -> Path:
    """A path under the package folder, e.g. data_path("worlds", "gdc_3ne.yaml")."""
    return package_share().joinpath(*parts)
