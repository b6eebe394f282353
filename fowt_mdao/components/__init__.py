"""Thin OpenMDAO ExplicitComponents: move data between OpenMDAO variables and physics functions."""
