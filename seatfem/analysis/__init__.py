"""Analyses: a sequence of steps, each with its own integrator, and the hooks that watch them."""

from seatfem.analysis.analysis import Analysis, AnalysisResult
from seatfem.analysis.energies import energy_components
from seatfem.analysis.progress import ProgressBar
from seatfem.analysis.step import Step

__all__ = ["Analysis", "AnalysisResult", "ProgressBar", "Step", "energy_components"]
