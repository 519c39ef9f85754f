"""Where the shipped scenarios, URDFs and sweeps are, found as the executable finds them
(src/experiment/data_dir.hpp), from this package's location instead of the executable's."""

import os
import pathlib


def data_dir():
    """$AEROWRENCH_DATA_DIR if set; else <prefix>/share/aerowrench for an install
    (<prefix>/lib/pythonX.Y/site-packages/aerowrench); else the nearest folder above the
    package holding experiments/paper/ (the source tree of a build tree); else None."""
    env = os.environ.get("AEROWRENCH_DATA_DIR")
    if env:
        return pathlib.Path(env)
    here = pathlib.Path(__file__).resolve().parent
    for folder in here.parents:
        installed = folder / "share" / "aerowrench"
        if (installed / "experiments" / "paper").is_dir():
            return installed
        if (folder / "experiments" / "paper").is_dir() and (folder / "scripts").is_dir():
            return folder
    return None


def data_path(relative):
    """A shipped file, e.g. data_path("experiments/paper/case_b_pendulum.yaml"), as a str."""
    root = data_dir()
    if root is None:
        raise FileNotFoundError(
            "aerowrench data folder not found; set AEROWRENCH_DATA_DIR")
    return str(root / relative)
