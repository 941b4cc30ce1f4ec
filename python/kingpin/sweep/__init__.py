"""Sweeps of the kingpin model over parameters, roads and speeds."""
