# framework: sources are listed here as they land.
