"""A progress bar in simulated time (tqdm): how far the run is, the current step Δt, the ETA."""

from __future__ import annotations

import time

from tqdm.auto import tqdm


class ProgressBar:
    """Follow a run of ``total`` simulated seconds.

    ``update(time, dt)`` moves the bar to simulated ``time`` (s) and shows the increment ``dt``;
    it redraws at most every ``min_interval`` wall-clock seconds, so an explicit loop may call
    it often. ``quiet=True`` shows nothing.
    """

    def __init__(self, total: float, start: float = 0.0, quiet: bool = False,
                 min_interval: float = 0.5, description: str = ""):
        self.start, self.quiet, self.min_interval = start, quiet, min_interval
        self._last_draw = 0.0
        self._bar = None if quiet else tqdm(total=total, unit="s(sim)", desc=description,
                                            bar_format="{l_bar}{bar}| {n:.4g}/{total:.4g} s "
                                                       "[{elapsed}<{remaining}{postfix}]")

    def describe(self, text: str) -> None:
        """Show ``text`` (the step name) before the bar."""
        if self._bar is not None:
            self._bar.set_description(text)

    def update(self, sim_time: float, dt: float) -> None:
        """Move to simulated time ``sim_time`` s, showing the increment ``dt`` s."""
        if self._bar is None:
            return
        now = time.perf_counter()
        if now - self._last_draw < self.min_interval:
            return
        self._last_draw = now
        self._bar.n = sim_time - self.start
        self._bar.set_postfix_str(f"dt={dt:.3g} s", refresh=False)
        self._bar.refresh()

    def close(self, sim_time: float | None = None) -> None:
        if self._bar is not None:
            if sim_time is not None:
                self._bar.n = sim_time - self.start
                self._bar.refresh()
            self._bar.close()
