"""Perception: the passive detector (YOLOv2-style), the FCN segmenter, corner extraction,
planar pose, rectification and OCR, and the Scanner that chains them."""
