"""The decision and dialogue layer: what the robot does with what it understood.

``ontology/`` understands a remark (analysis, scores, Algorithm 1's choice);
this package decides - act, offer, ask, decline or say what is missing - with
a model calibrated on labelled remarks, and holds the conversation and the
replies.  It may use every other layer; no other layer imports it.
"""
