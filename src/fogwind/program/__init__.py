"""fogwind.program"""
