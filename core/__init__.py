"""Pieces every htask layer shares: the error hierarchy and source positions of user files.

Nothing here imports anything heavy, so every command can use it at start-up.
"""
