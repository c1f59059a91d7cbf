# Robust kernel ablation: plain least squares instead of Huber (the 1 m gate stays).
base: ../puma.yaml
registration:
  kernel: {type: none}
