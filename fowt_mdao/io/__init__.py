"""Result files (JSON, CSV) and plots; every file is written atomically."""
