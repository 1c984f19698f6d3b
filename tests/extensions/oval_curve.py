"""A curve from outside the project: an ellipse given by its area and aspect ratio."""

import math

from autopilot.curves import Ellipse


class Oval(Ellipse):
    """The ellipse of area area_m2 whose a axis is `aspect` times its b axis (trajectory.params)."""

    config_keys = ("area_m2", "aspect")

    @classmethod
    def from_config(cls, center_en_m, rotation_rad, area_m2, aspect):
        b = math.sqrt(area_m2 / (math.pi * aspect))
        return cls(center_en_m, aspect * b, b, rotation_rad)
