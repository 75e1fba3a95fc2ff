"""htask.recipes"""
