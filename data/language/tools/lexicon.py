"""Hand-written lexicons for the corpus generator (indoor household / office
vocabulary). Plain data; no state."""

# Portable things, by kind. Multi-word entries are compound nouns: every word of
# them is labelled `object` (GUIDELINES.md, "Compound nouns").
SMALL = {
    "kitchen": [
        "cup", "mug", "glass", "bottle", "plate", "bowl", "fork", "knife", "spoon",
        "teaspoon", "saucer", "jar", "can", "kettle", "pan", "pot", "teapot", "tray",
        "ladle", "spatula", "whisk", "colander", "thermos", "flask", "jug", "pitcher",
        "lid", "container", "lunchbox", "coffee mug", "wine glass", "water bottle",
        "cutting board", "frying pan", "salt shaker", "pepper grinder", "tea cup",
        "soup bowl", "coffee pot", "baking tray", "oven mitt", "dish towel", "napkin",
        "placemat", "coaster", "straw", "chopsticks", "tumbler", "goblet",
    ],
    "food": [
        "apple", "banana", "orange", "lemon", "pear", "sandwich", "cookie", "cake",
        "bread", "loaf", "donut", "muffin", "pizza", "carrot", "tomato", "potato",
        "onion", "egg", "cheese", "yogurt", "broccoli", "hot dog", "cucumber", "cereal box", "milk carton", "juice box",
        "soda can", "beer can", "chocolate bar", "candy", "pie", "croissant", "grapes",
    ],
    "office": [
        "book", "notebook", "pen", "pencil", "marker", "folder", "binder", "envelope",
        "letter", "stapler", "scissors", "tape", "ruler", "eraser", "notepad",
        "calculator", "paper", "document", "clipboard", "highlighter", "magazine",
        "newspaper", "dictionary", "diary", "calendar", "sticky note", "paper clip",
        "pencil case", "file", "textbook", "novel", "map", "postcard", "card",
    ],
    "electronics": [
        "phone", "cellphone", "smartphone", "remote", "remote control", "laptop",
        "tablet", "charger", "cable", "headphones", "earphones", "mouse", "keyboard",
        "speaker", "camera", "watch", "game controller", "flashlight", "battery",
        "light bulb", "hard drive", "usb stick", "router", "alarm clock", "radio",
        "power bank", "webcam", "microphone", "e-reader", "joystick", "cell phone",
        "toaster", "tv remote", "mobile phone", "printer", "scanner",
    ],
    "textile": [
        "towel", "pillow", "cushion", "blanket", "sheet", "duvet", "rug", "mat",
        "curtain", "tablecloth", "pillowcase", "bath towel", "hand towel", "quilt",
        "throw", "doormat", "bathmat", "washcloth",
    ],
    "clothing": [
        "shirt", "t-shirt", "jacket", "coat", "sweater", "hoodie", "scarf", "glove",
        "hat", "cap", "sock", "shoe", "sneaker", "boot", "slipper", "sandal", "dress",
        "skirt", "jeans", "trousers", "shorts", "tie", "belt", "jumper", "cardigan",
        "raincoat", "beanie", "apron", "bathrobe", "pajamas",
    ],
    "bag": [
        "bag", "backpack", "handbag", "purse", "wallet", "suitcase", "briefcase",
        "basket", "box", "bucket", "crate", "shopping bag", "laundry basket",
        "toolbox", "case", "pouch", "tote bag", "gift box", "shoebox", "trash bag",
    ],
    "toiletry": [
        "toothbrush", "toothpaste", "soap", "shampoo", "sponge", "brush", "comb",
        "hairbrush", "razor", "towel rack", "toilet paper", "tissue box", "tissues",
        "lotion", "perfume", "deodorant", "hair dryer", "soap dispenser",
        "paper towel", "cotton swabs", "lipstick", "mouthwash",
    ],
    "decor": [
        "potted plant", "vase", "candle", "clock", "lamp", "plant", "flower pot", "picture frame",
        "photo", "painting", "poster", "mirror", "statue", "figurine", "ornament",
        "candle holder", "desk lamp", "table lamp", "houseplant",
        "cactus", "flowers", "wreath", "globe",
    ],
    "toy": [
        "teddy bear", "toy", "ball", "doll", "puzzle", "dice", "toy car", "robot toy",
        "stuffed animal", "kite", "frisbee", "yo-yo", "board game", "rubber duck",
        "building blocks", "tennis ball", "football", "basketball",
    ],
    "tool": [
        "screwdriver", "hammer", "wrench", "pliers", "drill", "tape measure", "saw",
        "broom", "mop", "dustpan", "vacuum cleaner", "ladder", "extension cord",
        "umbrella", "keys", "key", "glasses", "sunglasses", "lighter", "matches",
        "spray bottle", "watering can", "bin", "trash can", "wastebasket",
        "fire extinguisher", "first aid kit", "hair drier", "baseball bat",
        "tennis racket", "skateboard", "baseball glove", "sports ball", "iron",
    ],
    "animate": [
        "person", "man", "woman", "child", "boy", "girl", "baby", "cat", "dog",
        "kitten", "puppy", "bird", "lady", "toddler",
    ],
}

# Things with a location that others are described against (landmarks).
FURNITURE = [
    "table", "desk", "chair", "sofa", "couch", "armchair", "bed", "shelf",
    "bookshelf", "bookcase", "cabinet", "cupboard", "drawer", "dresser",
    "nightstand", "counter", "sink", "stove", "oven", "fridge", "refrigerator",
    "microwave", "dishwasher", "window", "door", "wall", "floor", "carpet", "rug",
    "bench", "stool", "coffee table", "dining table", "kitchen table",
    "kitchen counter", "tv stand", "fireplace", "mantelpiece", "windowsill",
    "bathtub", "shower", "toilet", "mirror", "wardrobe", "closet", "radiator",
    "stairs", "doorway", "corner", "countertop", "side table", "ottoman",
    "sideboard", "night table", "television", "tv", "computer", "monitor",
    "washing machine", "dryer", "laptop", "printer", "piano", "bed frame",
    "office chair", "filing cabinet", "coat rack", "hook", "box", "basket",
    "tray", "plate", "pillow", "blanket", "towel rail", "bedside table",
    "high chair", "crib", "shoe rack", "bar stool", "desk chair", "kitchen island",
]

ROOMS = [
    "kitchen", "living room", "bedroom", "bathroom", "dining room", "office",
    "study", "hallway", "corridor", "garage", "garden", "balcony", "entrance",
    "laundry room", "pantry", "basement", "attic", "lounge", "guest room",
    "kids room", "lobby", "meeting room", "break room", "storage room", "porch",
    "terrace", "master bedroom", "toilet", "playroom", "reception",
]

# Switchable things for change_state / check_state.
DEVICES = [
    "tv", "television", "light", "lights", "lamp", "radio", "computer", "laptop",
    "monitor", "fan", "heater", "air conditioner", "oven", "stove", "microwave",
    "dishwasher", "washing machine", "coffee machine", "kettle", "printer",
    "speaker", "music", "projector", "ceiling light", "desk lamp", "floor lamp",
    "reading lamp", "heating", "boiler", "dryer", "toaster", "vacuum cleaner",
    "air purifier", "stereo", "alarm", "kitchen light", "bathroom light",
    "porch light", "tv in the living room", "lights in the kitchen",
    "lamp on the desk", "fan in the bedroom", "radio in the kitchen", "screen",
]
OPENABLE = [
    "door", "window", "fridge", "refrigerator", "drawer", "cupboard", "cabinet",
    "curtains", "blinds", "wardrobe", "oven", "microwave", "front door",
    "back door", "garage door", "bedroom door", "kitchen window", "box", "closet",
    "tap", "faucet", "dishwasher", "washing machine", "gate", "shutters",
]

COLOURS = [
    "red", "blue", "green", "yellow", "white", "black", "grey", "gray", "brown",
    "orange", "pink", "purple", "beige", "silver", "gold", "golden", "navy",
    "teal", "cream", "tan", "maroon", "turquoise", "violet", "khaki", "ivory",
    "dark blue", "light blue", "dark green", "light green", "light grey",
    "dark grey", "dark brown", "light brown", "bright red", "pale yellow",
    "navy blue", "off-white", "lime", "magenta", "olive",
]
BASIC_COLOURS = ["red", "blue", "green", "yellow", "white", "black", "grey",
                 "brown", "orange", "pink", "purple", "silver"]

MATERIALS = {
    "kitchen": ["plastic", "glass", "ceramic", "metal", "steel", "stainless steel",
                "porcelain", "wooden", "paper", "aluminium", "clay", "copper", "tin"],
    "food": [],
    "office": ["paper", "plastic", "leather", "cardboard", "metal", "hardcover"],
    "electronics": ["plastic", "metal", "black plastic", "aluminium", "wireless"],
    "textile": ["cotton", "wool", "woollen", "fabric", "silk", "linen", "velvet",
                "fleece", "knitted", "terry", "satin"],
    "clothing": ["cotton", "wool", "woollen", "leather", "denim", "silk", "linen",
                 "knitted", "suede", "nylon", "fleece", "corduroy"],
    "bag": ["leather", "plastic", "cardboard", "canvas", "wicker", "paper",
            "wooden", "metal", "fabric", "straw"],
    "toiletry": ["plastic", "glass", "bamboo", "rubber"],
    "decor": ["glass", "ceramic", "metal", "wooden", "porcelain", "brass",
              "stone", "marble", "plastic", "clay"],
    "toy": ["plastic", "wooden", "rubber", "plush", "stuffed", "fabric"],
    "tool": ["metal", "plastic", "steel", "wooden", "rubber", "aluminium"],
    "animate": [],
    "furniture": ["wooden", "wood", "metal", "glass", "marble", "leather",
                  "plastic", "oak", "pine", "stone", "wicker", "fabric", "velvet"],
}

SIZES = ["small", "big", "large", "tiny", "huge", "tall", "short", "long",
         "little", "wide", "thin", "thick", "medium", "narrow", "giant", "mini",
         "oversized"]
PATTERNS = ["striped", "checkered", "plaid", "floral", "polka dot", "spotted",
            "dotted", "patterned", "flowered", "printed", "plain", "tartan",
            "checked", "zigzag", "camouflage", "paisley"]
SHAPES = ["round", "square", "rectangular", "oval", "circular", "triangular",
          "cylindrical", "flat", "curved", "heart-shaped", "star-shaped"]
STATES = {
    "kitchen": ["empty", "full", "dirty", "clean", "broken", "half full", "wet",
                "stacked", "upside down", "cracked", "chipped", "used"],
    "food": ["ripe", "sliced", "half eaten", "peeled", "fresh", "rotten", "wrapped",
             "opened", "cut"],
    "office": ["open", "closed", "folded", "crumpled", "torn", "old", "new",
               "stacked", "used", "worn"],
    "electronics": ["switched on", "switched off", "turned on", "turned off",
                    "plugged in", "unplugged", "broken", "charging", "open", "closed",
                    "on", "off", "old", "new"],
    "textile": ["folded", "unfolded", "crumpled", "rolled up", "dirty", "clean",
                "wet", "dry", "hanging", "messy", "wrinkled"],
    "clothing": ["folded", "dirty", "clean", "wet", "hanging", "crumpled", "worn",
                 "new", "old", "torn", "wrinkled"],
    "bag": ["open", "closed", "empty", "full", "packed", "zipped", "unzipped",
            "old", "new", "overflowing"],
    "toiletry": ["open", "closed", "empty", "full", "used", "wet", "new"],
    "decor": ["lit", "unlit", "broken", "dusty", "empty", "old", "switched on",
              "turned off", "hanging", "tilted"],
    "toy": ["broken", "old", "new", "deflated", "dirty"],
    "tool": ["broken", "old", "rusty", "new", "folded", "closed", "open"],
    "animate": ["sleeping", "young", "old", "smiling", "sitting", "standing"],
    "furniture": ["open", "closed", "empty", "messy", "clean", "dirty", "unmade",
                  "made", "cluttered", "tidy", "broken", "old", "half open",
                  "switched on", "switched off"],
}

# Spatial relations as (prefix words, suffix words); the landmark NP goes between.
RELATIONS = [
    "on", "on", "on", "in", "in", "on top of", "inside", "under", "underneath",
    "beneath", "next to", "next to", "beside", "near", "near", "behind",
    "in front of", "in front of", "above", "below", "against", "by", "at",
    "to the left of", "to the right of", "on the left of", "on the right of",
    "close to", "across from", "leaning against", "hanging on", "sitting on",
    "lying on", "standing on", "in the corner of", "on the edge of",
    "at the edge of", "in the middle of", "at the bottom of", "on the side of",
    "mounted on", "attached to", "hanging from", "resting on", "placed on",
    "in the center of", "at the foot of", "outside", "along", "around",
]
IN_ROOM = ["in", "in", "inside", "in the middle of", "at the back of", "in the corner of"]

# Parts of objects (GUIDELINES.md, "Parts"): part noun is `object`, the whole
# after "of" is `spatial_landmark`.
PARTS = [
    ("handle", ["mug", "cup", "door", "drawer", "pan", "suitcase", "fridge", "bag"]),
    ("leg", ["table", "chair", "desk", "bed", "stool", "sofa"]),
    ("door", ["fridge", "oven", "microwave", "cabinet", "wardrobe", "car"]),
    ("screen", ["laptop", "phone", "tv", "monitor", "tablet", "computer"]),
    ("lid", ["pot", "jar", "box", "kettle", "bin", "toilet", "laptop"]),
    ("cap", ["bottle", "pen", "marker", "toothpaste"]),
    ("arm", ["sofa", "chair", "armchair", "couch"]),
    ("knob", ["door", "drawer", "stove", "cabinet", "radio"]),
    ("cover", ["book", "notebook", "sofa", "cushion", "magazine"]),
    ("edge", ["table", "desk", "bed", "counter", "shelf", "sink"]),
    ("strap", ["bag", "backpack", "watch", "camera", "handbag"]),
    ("cord", ["lamp", "phone charger", "kettle", "laptop charger", "toaster"]),
    ("shade", ["lamp", "desk lamp", "floor lamp"]),
    ("back", ["chair", "sofa", "couch", "tv", "bench"]),
    ("top", ["table", "desk", "dresser", "fridge", "shelf", "stove"]),
    ("keyboard", ["laptop", "computer"]),
    ("frame", ["picture", "mirror", "window", "bed", "door"]),
    ("spout", ["kettle", "teapot", "watering can"]),
    ("blade", ["knife", "fan", "scissors"]),
    ("buttons", ["remote", "shirt", "coat", "phone"]),
]

CONTENTS = [
    ("cup", ["coffee", "tea", "water", "milk", "juice", "hot chocolate"]),
    ("mug", ["coffee", "tea", "hot chocolate"]),
    ("glass", ["water", "wine", "milk", "juice", "orange juice", "beer"]),
    ("bowl", ["soup", "cereal", "fruit", "rice", "salad", "pasta", "popcorn"]),
    ("plate", ["food", "cookies", "pasta", "fries", "vegetables", "cake"]),
    ("bottle", ["water", "wine", "milk", "beer", "ketchup", "oil", "shampoo"]),
    ("box", ["tissues", "cereal", "chocolates", "toys", "books", "tools"]),
    ("jar", ["jam", "honey", "cookies", "coffee", "pickles"]),
    ("basket", ["laundry", "fruit", "apples", "toys", "bread"]),
    ("pile", []),
]

# Quantity nouns ("a pair of shoes"): `other`; the counted noun is `object`.
QUANTITY = [("pair of", ["shoes", "socks", "gloves", "scissors", "glasses", "jeans",
                         "slippers", "boots", "headphones", "sneakers"]),
            ("stack of", ["plates", "books", "papers", "towels", "bowls", "magazines",
                          "boxes", "cups", "folders", "napkins"]),
            ("pile of", ["clothes", "books", "laundry", "papers", "towels", "toys",
                         "shoes", "magazines", "blankets", "dishes"]),
            ("bunch of", ["bananas", "flowers", "keys", "grapes", "pens", "cables"]),
            ("set of", ["keys", "knives", "pens", "tools", "glasses", "spoons"]),
            ("row of", ["books", "bottles", "chairs", "cups", "jars", "shoes"]),
            ("piece of", ["paper", "cake", "cloth", "bread", "tape", "furniture",
                          "pizza", "wood"]),
            ("part of", ["table", "wall", "chair", "sofa", "bed", "window", "floor",
                         "cabinet", "desk", "door", "rug", "counter"]),
            ("slice of", ["pizza", "bread", "cake", "lemon", "cheese", "apple"])]

NUMBERS = ["two", "three", "four", "five", "six", "several", "many", "2", "3", "4",
           "some", "a few", "a couple of"]

PEOPLE = ["me", "me", "me", "me", "him", "her", "us", "john", "mary", "anna",
          "peter", "david", "sarah", "tom", "lucy", "grandma", "grandpa", "mom",
          "dad", "my mother", "my father", "my wife", "my husband", "my son",
          "my daughter", "the guest", "the guests", "the kids", "the children",
          "the visitor", "the lady on the sofa", "the man in the kitchen",
          "the woman at the door", "my friend", "the doctor", "the nurse",
          "the boss", "my colleague", "the baby", "grandmother", "the old man"]

PLURAL_IRREG = {
    "knife": "knives", "shelf": "shelves", "scissors": "scissors", "glasses": "glasses",
    "sunglasses": "sunglasses", "headphones": "headphones", "earphones": "earphones",
    "keys": "keys", "jeans": "jeans", "trousers": "trousers", "shorts": "shorts",
    "pajamas": "pajamas", "tissues": "tissues", "grapes": "grapes", "dice": "dice",
    "chopsticks": "chopsticks", "pliers": "pliers", "flowers": "flowers",
    "matches": "matches", "bread": "loaves of bread", "cheese": "cheeses",
    "building blocks": "building blocks", "cotton swabs": "cotton swabs",
    "mouse": "mice", "potato": "potatoes", "tomato": "tomatoes", "paper": "papers",
    "candy": "candies", "battery": "batteries", "diary": "diaries",
    "dictionary": "dictionaries", "strawberry": "strawberries", "loaf": "loaves",
    "throw": "throws", "toothpaste": "toothpastes", "lotion": "lotions",
    "yogurt": "yogurts", "perfume": "perfumes", "tape": "tapes", "music": "music",
    "heating": "heating", "lights": "lights", "curtains": "curtains",
    "blinds": "blinds", "shutters": "shutters",
}

# Landmarks by what a preposition needs (keeps "in the wall" / "under the
# bathroom" out of the data).
SURFACES = [
    "table", "desk", "counter", "kitchen counter", "shelf", "bookshelf", "bed",
    "sofa", "couch", "armchair", "chair", "floor", "windowsill", "nightstand",
    "bedside table", "dresser", "coffee table", "dining table", "kitchen table",
    "side table", "tv stand", "stool", "bench", "tray", "mantelpiece", "ottoman",
    "sideboard", "kitchen island", "washing machine", "fridge", "microwave",
    "rug", "carpet", "countertop", "top shelf", "bottom shelf", "cabinet",
    "night table", "desk chair", "office chair", "piano", "filing cabinet",
    "stove", "radiator", "bar stool", "shoe rack", "plate", "pillow", "box",
    "cupboard", "ironing board", "mat", "doormat", "bathroom counter",
]
CONTAINERS = [
    "drawer", "cabinet", "cupboard", "fridge", "refrigerator", "box", "basket",
    "sink", "oven", "microwave", "wardrobe", "closet", "bin", "trash can", "bag",
    "backpack", "dishwasher", "washing machine", "laundry basket", "bucket",
    "suitcase", "toolbox", "shoebox", "bowl", "bathtub", "top drawer",
    "kitchen cabinet", "freezer", "pantry", "cardboard box", "shopping bag",
    "desk drawer", "medicine cabinet", "mug", "cup", "jar", "container",
    "chest", "crate", "pot",
]
UNDER = ["table", "desk", "bed", "sofa", "couch", "chair", "sink", "bench",
         "coffee table", "stairs", "dining table", "kitchen table", "armchair",
         "pillow", "blanket", "cushion", "newspaper", "counter", "window", "shelf"]
NEAR = sorted(set(SURFACES + [
    "door", "window", "wall", "fireplace", "tv", "television", "stairs",
    "doorway", "piano", "mirror", "plant", "lamp", "computer", "printer",
    "front door", "sink", "oven", "bathtub", "toilet", "shower", "wardrobe",
    "closet", "fridge", "refrigerator", "dishwasher", "entrance", "balcony door",
    "laptop", "monitor", "bookcase", "coat rack", "bin", "trash can",
    "kitchen door", "window sill", "heater", "air conditioner", "vase",
]) - {"plate", "pillow", "mat", "floor", "top shelf", "bottom shelf", "tray"})
WALLISH = ["wall", "door", "fridge", "hook", "coat rack", "cabinet door",
           "bathroom door", "towel rail", "window", "mirror"]

REL_CLASS = {
    "on": SURFACES, "on top of": SURFACES, "onto": SURFACES, "back on": SURFACES,
    "lying on": SURFACES, "standing on": SURFACES, "sitting on": SURFACES,
    "resting on": SURFACES, "placed on": SURFACES, "on the edge of": SURFACES,
    "at the edge of": SURFACES, "in the middle of": SURFACES + ["rug", "floor"],
    "in the center of": SURFACES, "on the side of": SURFACES,
    "in": CONTAINERS, "inside": CONTAINERS, "into": CONTAINERS, "back in": CONTAINERS,
    "at the bottom of": CONTAINERS + ["stairs"], "from inside": CONTAINERS,
    "out of": CONTAINERS,
    "under": UNDER, "underneath": UNDER, "beneath": UNDER, "from under": UNDER,
    "hanging on": WALLISH, "mounted on": WALLISH, "attached to": WALLISH,
    "hanging from": WALLISH + ["ceiling"], "leaning against": ["wall", "door", "table",
                                                               "desk", "sofa", "bed"],
    "against": ["wall", "door", "table", "desk", "sofa", "bed", "window"],
    "in the corner of": [], "at the back of": [],
}
# Prepositions that can also take a room ("in the kitchen").
ROOM_PREPS = {"in", "inside", "into", "in the corner of", "at the back of", "to",
              "towards", "from", "out of", "in the middle of", "back in",
              "from inside"}
