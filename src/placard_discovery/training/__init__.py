"""Training of the learned models of :mod:`placard_discovery.perception`: the rendered frames
(:mod:`.frames`), the detector, its verifier and the placard segmenter. Nothing at run time
imports this package."""
