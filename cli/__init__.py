"""htask.cli"""
