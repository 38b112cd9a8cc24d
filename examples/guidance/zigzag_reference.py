"""The zig-zag heading reference both guidance FMUs give (zigzag.py: FMI 2.0 by PythonFMU,
zigzag3.py: FMI 3.0 by pythonfmu3): +amplitude and -amplitude in turn every `period` seconds
from t = `first`, each switch smoothed by the position-type smooth step s^3 (10 - 15 s + 6 s^2)
over `duration` seconds. Plain Python: it travels in each FMU as a project file."""


def smooth(s):
    s = min(max(s, 0.0), 1.0)
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)


def zigzag(t, amplitude, first, period, duration, stop=1e9):
    """The heading reference [rad] at time t [s]."""
    value = amplitude * smooth((t - first) / duration)
    k = 1
    while first + k * period < stop and first + k * period <= t:
        sign = -1.0 if k % 2 else 1.0
        value += sign * 2.0 * amplitude * smooth((t - first - k * period) / duration)
        k += 1
    return value
