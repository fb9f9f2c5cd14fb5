# Real-data mode on the dataset that tests/configs/other_setup.yaml generated, copied to other_data/.
synthetic: false
inputs: {indentation: other_data/indentation.csv, friction: other_data/friction.csv}
