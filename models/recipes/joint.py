# JointNet: per-vertex displacement towards the skeleton and attention, then the learnt mean-shift
# bandwidth. Two stages:
# 1. pretrain from scratch: Chamfer of the displaced vertices + attention BCE, 40 epochs
#    (about 3.6 minutes an epoch on one CPU core);
# 2. fine-tune through a differentiable mean-shift (learns h) with the coverage term that asks each
#    reference joint for a cluster, 1,000 Adam steps at a tenth of the learning rate.
net = "joint"
stages = [
    dict(epochs=40, lr=1e-3),
    dict(stage="meanshift", init="joint-stage0", lr=1e-4, epochs=2, max_steps=1000),
]
