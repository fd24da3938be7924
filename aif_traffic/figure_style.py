"""The figures' print conventions as constants (no matplotlib import: the CLI reads them to build
its options): file formats, resolution, the colour-blind-safe line colours and styles, the colour map."""

FORMATS = ("png", "pdf", "svg")
DEFAULT_DPI = 150  # [dots per inch] of PNGs (and of the raster parts, colour maps, inside a PDF or SVG)
# Okabe & Ito (2008), the colour-blind-safe palette: black, blue, vermillion, bluish green,
# reddish purple, orange, sky blue
PALETTE = ("#000000", "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9")
LINESTYLES = ("-", "--", "-.", ":")  # a second cue beside colour, for greyscale print
COLOUR_MAP = "viridis"  # perceptually uniform, lightness monotonic: reads in greyscale and with red-green colour blindness
