"""Who drives an episode, and running one."""
