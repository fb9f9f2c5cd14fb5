# Real-data mode on the dataset that tests/configs/other_setup.yaml generated (tests/conftest.py
# `other_run` moves it here), under names a shell would mangle: spaces, quotes, $(...), backticks,
# ;, &, ( and non-ASCII. No QA_INJECTED file may appear (tests/test_bad_input.py).
synthetic: false
inputs:
  indentation: "other_data/my data 'v1' \"final\"; (copy) $(touch QA_INJECTED) ü.csv"
  friction: "other_data/fric tion `touch QA_INJECTED2` & ; ( é.csv"
