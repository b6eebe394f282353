"""Pure numpy/scipy physics: no OpenMDAO, no file I/O, no imports from the rest of fowt_mdao."""
