"""fogwind.runlog"""
