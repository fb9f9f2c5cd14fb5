# A float where an integer is needed (range(200.0) fails in a job today).
replicates:
  n: 200.0
  noise_a_um: [0.5]
