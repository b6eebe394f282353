"""fowt_mdao: hybrid frequency-time domain design of floating offshore wind spar platforms."""

__version__ = "0.1.0"
