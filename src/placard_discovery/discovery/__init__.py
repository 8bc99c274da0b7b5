"""Placard discovery strategies (IFE, WD, FE), viewpoint selection and the semantic map."""
