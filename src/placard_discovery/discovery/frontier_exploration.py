"""Plain frontier exploration, FE: the control of the experiments.

Exploration only, with the passive detector running and its sightings logged, but no
interrupt and no active scan. IFE's runtime over FE's on the same seed, divided by the
placards IFE found, is what each interrupt costs (the paper: "on the order of ten
seconds" per placard).
"""

from __future__ import annotations

from typing import List


class FrontierExploration:
    name = "fe"

    def __init__(self, port, params=None):
        self.port = port
        self.state = "exploring"
        self.n_interrupts = 0
        self.n_scans = 0
        self.scan_times: List[float] = []
        self.n_detection_frames = 0       # frames with at least one passive detection

    @property
    def finished(self) -> bool:
        return self.state == "done"

    def tick(self) -> None:
        if self.state == "exploring" and self.port.exploration_done():
            self.state = "done"
            self.port.log(f"fe: exploration done; detections in {self.n_detection_frames} frames")

    def on_detections(self, frame, detections) -> None:
        if detections:
            self.n_detection_frames += 1

    def on_drive_result(self, success: bool, reason: str = "") -> None:
        """FE never drives on its own."""
