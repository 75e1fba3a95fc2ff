"""htask.cli.commands"""
