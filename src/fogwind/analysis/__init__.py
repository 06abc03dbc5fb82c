"""fogwind.analysis"""
