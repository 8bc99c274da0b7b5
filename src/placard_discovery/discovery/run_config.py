"""The runner's configuration: one trial's world, strategy, seed, rates and parts."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Optional

from placard_discovery import _core
from placard_discovery.discovery.frontier_exploration import FrontierExploration
from placard_discovery.discovery.interruptable_exploration import (IFEParams,
                                                                    InterruptableFrontierExploration)
from placard_discovery.discovery.wall_scanning import WallScanningDiscovery, WallScanParams
from placard_discovery.exploration.driver import REPLAN_ON_CLEARED_GOAL

if TYPE_CHECKING:
    from placard_discovery.exploration.explorer import ExplorerParams

_ROBOT = _core.InflationParams()   # the robot's costmap radii
STRATEGIES = {"ife": InterruptableFrontierExploration, "wd": WallScanningDiscovery,
              "fe": FrontierExploration}


@dataclass
class RunConfig:
    world: str = "gdc_3ne"
    strategy: str = "ife"
    seed: int = 0
    out_dir: Optional[str] = None
    resume: bool = False
    control_hz: float = 10.0          # navigator + simulator step rate [Hz]
    camera_hz: float = 5.0            # frames rendered, detector run [Hz]
    map_hz: float = 2.0               # depth frames inserted into the OctoMap [Hz]
    scan_time_s: float = 2.0          # the robot stands still this long per active scan [s]
    time_limit_s: Optional[float] = None  # None: 4 h for ife/fe, 16 h for wd (simulated)
    random_start: Optional[bool] = None   # None: the world's start for seed 0, random otherwise
    # costmap (costmap_2d inflation layer names)
    look_around_rad_s: float = 0.8    # in-place turn rate of a look-around [rad/s]
    replan_on_cleared_goal: bool = REPLAN_ON_CLEARED_GOAL   # False: every goal driven to its end (paper)
    inscribed_radius_m: float = _ROBOT.inscribed_radius   # the C++ defaults: one place
    inflation_radius_m: float = _ROBOT.inflation_radius
    cost_scaling_factor: float = _ROBOT.cost_scaling_factor
    free_threshold: int = 60          # cells below this cost are free for viewpoints and WD
    # Register only readings whose text matches the room-number pattern: a quad that
    # reads "EXIT" or "JWT" is a sign, not a placard. A placard read wrongly once is
    # retried (IFE's bounded attempts).
    register_off_pattern: bool = False
    floor: Optional[str] = None       # the semantic map's floor prior ("4": readings of another
                                      # floor's rooms vote for this floor's); None: none
    explorer: Optional["ExplorerParams"] = None   # None: the explorer's defaults
    ife: IFEParams = field(default_factory=IFEParams)
    wd: WallScanParams = field(default_factory=WallScanParams)
    camera: str = "ideal"             # "ideal": the renderer's pinhole frame with 1-3 grey levels
                                      # of noise; "realistic": sim.camera_model's, drawn per seed
                                      # (blur, exposure, noise, lens, JPEG, Kinect depth)
    localization: str = "ground_truth"   # where the stack takes the robot's pose from
                                      # (localization.LOCALIZATIONS): the simulator's truth, the
                                      # wheel odometry alone, or the SLAM
    map_rebuild: bool = False         # with a SLAM: rebuild the map from its frames (and move the
                                      # placards) when the pose graph moves their keyframes (off:
                                      # on office_small it did not help yet, docs/localization.md)
    odometry: str = "realistic"       # the wheel odometry: "realistic" (sim.wheel_odometry's errors,
                                      # drawn per seed) or "ideal" (the true motion)
    detector: str = "yolo"            # "yolo" (trained) or "oracle" (ground-truth boxes)
    detector_threshold: Optional[float] = None   # None: the model's operating threshold
    detector_weights: Optional[str] = None   # None: models/detector.pt
    verifier_weights: Optional[str] = "default"   # the detector's second look; None or "none": the net alone
    segmenter_weights: Optional[str] = None  # None: models/segmenter.pt
    # One torch thread: the trial is one process doing one thing at a time, and with two
    # OpenMP threads on a busy 2-core machine the spinning workers cost 20x (measured:
    # detector 24 ms with 1 thread, 600 ms with 2 while another process ran).
    torch_threads: int = 1
    progress: bool = True

    def limit_s(self) -> float:
        if self.time_limit_s is not None:
            return float(self.time_limit_s)
        return 16 * 3600.0 if self.strategy == "wd" else 4 * 3600.0
