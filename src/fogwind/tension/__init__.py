"""fogwind.tension"""
