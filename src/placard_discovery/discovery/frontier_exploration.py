"""Plain frontier exploration, FE: the control of the experiments.

Exploration only, with the passive detector running and its sightings logged, but no
interrupt and no active scan. IFE's runtime over FE's on the same seed, divided by the
placards IFE found, is what each interrupt costs (the paper: "on the order of ten
seconds" per placard).
"""

from __future__ import annotations

from placard_discovery.discovery.port import Strategy


class FrontierExploration(Strategy):
    name = "fe"

    def __init__(self, port, params=None):
        super().__init__(port)
        self.n_detection_frames = 0       # frames with at least one passive detection

    def tick(self) -> None:
        if self.state == "exploring" and self.port.exploration_done():
            self.state = "done"
            self.port.log(f"fe: exploration done; detections in {self.n_detection_frames} frames")

    def stats(self) -> dict:
        return {"detection_frames": self.n_detection_frames}

    def on_detections(self, frame, detections) -> None:
        if detections:
            self.n_detection_frames += 1

    def on_drive_result(self, success: bool, reason: str = "") -> None:
        """FE never drives on its own."""
