"""The decision and dialogue layer: what the robot does with what it understood.

``ontology/`` perceives a remark (analysis, scores, lifts); this package
chooses (Algorithm 1, :mod:`htask.agent.choice`) and decides - act, offer, ask, decline or say what is missing - with
a model calibrated on labelled remarks, and holds the conversation and the
replies.  It may use every other layer; no other layer imports it.
"""
