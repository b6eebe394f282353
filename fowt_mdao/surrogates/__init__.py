"""Surrogates: datasets (sharded, resumable), networks, training, metrics and predictors."""
