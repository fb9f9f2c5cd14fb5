"""The report's own tables: its first screen (verdicts and summary) and the solver's hard cases."""
