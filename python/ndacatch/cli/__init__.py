"""The command line: `ndacatch` (`commands`: analyze, catch, campaign, report, plan) and
`ndacatch-run` (`run_app`: the C++ timing app with the package's hand and scenario)."""

from ndacatch.cli.commands import CliError, build_parser, load_matrix, main

__all__ = ["CliError", "build_parser", "load_matrix", "main"]
