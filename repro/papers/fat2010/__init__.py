"""fat2010: its own experiment kinds, figure kinds and metrics (registered by short name, repro.registry)."""
