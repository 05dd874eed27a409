# The analytic check of the Sobol estimators (docs/design.md section 17): the Ishigami function
# y = sin x1 + 7 sin^2 x2 + 0.1 x3^4 sin x1 on [-pi, pi]^3, whose indices are known in
# closed form: S1 = 0.3139, 0.4424, 0 and ST = 0.5576, 0.4424, 0.2437. N = 1024 base
# samples (5120 points) land within 0.03 of them; it runs in well under a second.
name: ishigami-sobol
description: Sobol indices of the Ishigami function, the analytic check
method: sobol
model: ishigami
outputs: [y]
seed: 1
sobol:
  base_samples: 1024
  second_order: false
bootstrap:
  resamples: 1000
  confidence: 0.95
parameters:
  - {name: x1, bounds: [-3.141592653589793, 3.141592653589793]}
  - {name: x2, bounds: [-3.141592653589793, 3.141592653589793]}
  - {name: x3, bounds: [-3.141592653589793, 3.141592653589793]}
