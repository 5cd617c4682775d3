"""Benchmark: the design review in Voila, from a changed duty-cycle input, and from a changed
assumption (the load factor fw), to the updated verdict.

Target: median <= 150 ms. Run by `make bench` (needs Debian's chromium).
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from browser import SET_AND_TIME, browser, server  # noqa: E402

TARGET_MS = 150.0


CHANGES = (  # (what, input selector, two values to alternate)
    ("duty-cycle input -> verdict", ".review-torque-0 input", ("12", "4")),
    ("assumption (fw) -> verdict", ".review-load-factor input", ("1.5", "1")),
)


def main(rounds: int = 15) -> int:
    results = []
    with tempfile.TemporaryDirectory() as tmp, server("voila", Path(tmp)) as url, browser() as page:
        page.goto(url, timeout=120_000)
        page.locator(".review-verdict").get_by_text("passes every check").wait_for(timeout=120_000)
        for what, selector, values in CHANGES:
            times = []
            for i in range(rounds):
                times.append(page.evaluate(SET_AND_TIME, [selector, values[i % 2]]))
                time.sleep(1.0)  # let the plots that follow the verdict finish before the next change
            results.append((what, times))
    for what, times in results:
        median = statistics.median(times)
        print(f"{'browser round trip: ' + what + ' (Voila)':<48}  {median:8.1f} ms  {TARGET_MS:8.1f} ms  "
              f"{'ok' if median <= TARGET_MS else 'MISSED'}  (min {min(times):.1f}, max {max(times):.1f}, n={rounds})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
