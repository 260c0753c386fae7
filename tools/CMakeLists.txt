# tools: ttr-eval and data builders arrive with the language and grounding issues.
