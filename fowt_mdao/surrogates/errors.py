"""Errors shared by the surrogate predictors."""


class SurrogateDomainError(ValueError):
    """A query outside a surrogate's training domain (the predictors never extrapolate)."""
