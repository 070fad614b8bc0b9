"""Speed benchmarks (`urbandrive bench ...`): each prints JSON figures, measured side by side."""
