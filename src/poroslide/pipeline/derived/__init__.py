"""The run's derived tables, each computed by a rule: fits, Péclet numbers, the model branch and
fields, sliding fits, friction regimes, the scenes chosen from the data, the figures' and report's
tables."""
