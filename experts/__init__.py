"""Rule-based expert drivers. They read the env's privileged ``WorldView`` and return controls."""

from experts.rule_based import ExpertConfig, RuleBasedExpert

__all__ = ["ExpertConfig", "RuleBasedExpert"]
