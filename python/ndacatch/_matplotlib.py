"""matplotlib for the package's pictures: imported on first use, off-screen (Agg)."""

from __future__ import annotations


def pyplot():
    """matplotlib.pyplot on the Agg backend (files only, no display needed)."""
    import matplotlib  # noqa: PLC0415 - imported when a picture is drawn, not with the package

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    return plt
