"""htask.ontology"""
