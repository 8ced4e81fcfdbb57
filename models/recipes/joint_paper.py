# JointNet at the paper's widths (6.0M parameters, about 678 ms a step on one CPU core: a GPU
# recipe), otherwise as joint.py: 100 epochs of pretraining, then the same mean-shift fine-tune.
#   python -m models.rignet.train models/recipes/joint_paper.py --config device=cuda max_minutes=9
net = "joint"
paper = dict(conv=(64, 256, 512), glob=1024, head=(1024, 256))
stages = [
    dict(paper, epochs=100, lr=1e-3, run="joint-paper-stage0"),
    dict(paper, stage="meanshift", init="joint-paper-stage0", lr=1e-4, epochs=2, max_steps=1000,
         run="joint-paper"),
]
