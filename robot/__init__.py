"""htask.robot"""
