# pha: filled in by later steps
