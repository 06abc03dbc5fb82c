"""fogwind.machine"""
