"""Data shipped with ndacatch: the NDA Hand and arm URDFs and the scenario files."""

from pathlib import Path

DATA_DIR = Path(__file__).resolve().parent
NDA_HAND_URDF = DATA_DIR / "nda_hand.urdf"
NDA_ARM_URDF = DATA_DIR / "nda_arm.urdf"  # the catching stage; composed with the hand
