"""Physical constants the library's models share (one name each)."""

#: standard gravity [m/s^2], along -z of {0}
G_EARTH = 9.81
