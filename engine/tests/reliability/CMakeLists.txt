# Reliability regression tests (issue 11): reproducers of crashes and hangs, limits, safe writes.
