"""The paper's facts (a placeholder: the paper's vocabulary is being gathered here)."""
