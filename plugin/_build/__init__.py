"""Build tooling of the package (used by ``setup.py`` at installation, not by runs)."""
