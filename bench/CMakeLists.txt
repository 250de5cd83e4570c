# bench-A entry points (see docs/performance.md)
