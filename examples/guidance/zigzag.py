"""A guidance component built by a third-party tool (PythonFMU): a zig-zag heading reference that
switches between +amplitude and -amplitude every `period` seconds from t = `first`, each switch
smoothed by the position-type smooth step s^3 (10 - 15 s + 6 s^2) over `duration` seconds. It has
no inputs; its output is the value at the end of each step. Build it with its reference function:
`pythonfmu build -f zigzag.py zigzag_reference.py`."""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real

from zigzag_reference import zigzag


class ZigZag(Fmi2Slave):
    author = "invsim tests"
    description = "Zig-zag heading reference between two headings, smoothed switches"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.amplitude = math.radians(20.0)
        self.first = 5.0
        self.period = 20.0
        self.duration = 4.0
        self.psi = 0.0
        for name, desc in [("amplitude", "heading either side of 0 [rad]"),
                           ("first", "start of the first switch [s]"),
                           ("period", "time between switches [s]"),
                           ("duration", "length of each smoothed switch [s]")]:
            self.register_variable(Real(name, causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.tunable, description=desc))
        self.register_variable(Real("psi", causality=Fmi2Causality.output,
                                    description="heading reference [rad]"))

    def value(self, t):
        return zigzag(t, self.amplitude, self.first, self.period, self.duration)

    def exit_initialization_mode(self):
        self.psi = self.value(getattr(self, "start", 0.0))

    def setup_experiment(self, start_time, stop_time, tolerance):
        self.start = start_time

    def do_step(self, current_time, step_size):
        self.psi = self.value(current_time + step_size)
        return True
