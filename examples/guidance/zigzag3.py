"""The zig-zag guidance of zigzag.py as an FMI 3.0 Co-Simulation FMU built by another
third-party tool, pythonfmu3: `pythonfmu3 build -f zigzag3.py zigzag_reference.py` (the same
reference function, which travels in the FMU as a project file). Its output psi is the heading
reference at the end of each step."""

import math

from pythonfmu3 import Fmi3Causality, Fmi3Slave, Fmi3Variability, Float64

from zigzag_reference import zigzag


class ZigZag3(Fmi3Slave):
    author = "invsim tests"
    description = "Zig-zag heading reference between two headings, smoothed switches (FMI 3)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.time = 0.0
        self.amplitude = math.radians(20.0)
        self.first = 5.0
        self.period = 20.0
        self.duration = 4.0
        self.psi = 0.0
        self.register_variable(Float64("time", causality=Fmi3Causality.independent,
                                       variability=Fmi3Variability.continuous))
        for name, desc in [("amplitude", "heading either side of 0 [rad]"),
                           ("first", "start of the first switch [s]"),
                           ("period", "time between switches [s]"),
                           ("duration", "length of each smoothed switch [s]")]:
            self.register_variable(Float64(name, causality=Fmi3Causality.parameter,
                                           variability=Fmi3Variability.tunable,
                                           description=desc))
        self.register_variable(Float64("psi", causality=Fmi3Causality.output,
                                       description="heading reference [rad]"))

    def value(self, t):
        return zigzag(t, self.amplitude, self.first, self.period, self.duration)

    def exit_initialization_mode(self):
        self.psi = self.value(self.time)

    def do_step(self, current_time, step_size):
        self.psi = self.value(current_time + step_size)
        return True
