"""The NoCrash-like benchmark: fixed routes per town, the four conditions, and evaluation."""
