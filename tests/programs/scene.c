/* scene: a torus, a cone and a sphere lit by two lights (a white directional
   one and a bluish positional one), drawn directly each frame (no display
   lists). Key 'a' toggles the global ambient term, 'f' flat/smooth shading. */
#include <GL/glut.h>

static int flat = 0, bright_ambient = 0;

static void init(void)
{
    GLfloat ambient0[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat diffuse0[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat specular0[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat position0[] = {1.0f, 1.0f, 1.0f, 0.0f};
    GLfloat diffuse1[] = {0.3f, 0.3f, 0.8f, 1.0f};
    GLfloat position1[] = {-3.0f, -2.0f, 2.0f, 1.0f};

    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse0);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular0);
    glLightfv(GL_LIGHT0, GL_POSITION, position0);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse1);
    glLightfv(GL_LIGHT1, GL_POSITION, position1);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glDepthFunc(GL_LESS);
    glEnable(GL_DEPTH_TEST);
}

static void setMaterial(GLfloat r, GLfloat g, GLfloat b, GLfloat shininess)
{
    GLfloat diffuse[4];
    GLfloat specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
    diffuse[0] = r;
    diffuse[1] = g;
    diffuse[2] = b;
    diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void display(void)
{
    GLfloat dim[] = {0.2f, 0.2f, 0.2f, 1.0f};
    GLfloat strong[] = {0.5f, 0.5f, 0.5f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, bright_ambient ? strong : dim);
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);

    glPushMatrix();
    glTranslatef(-0.75f, 0.5f, 0.0f);
    glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
    setMaterial(0.9f, 0.3f, 0.2f, 10.0f);
    glutSolidTorus(0.275, 0.85, 15, 15);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-0.75f, -0.5f, 0.0f);
    glRotatef(270.0f, 1.0f, 0.0f, 0.0f);
    setMaterial(0.2f, 0.8f, 0.3f, 50.0f);
    glutSolidCone(1.0, 2.0, 15, 15);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.75f, 0.0f, -1.0f);
    setMaterial(0.3f, 0.4f, 0.9f, 90.0f);
    glutSolidSphere(1.0, 15, 15);
    glPopMatrix();

    glPopMatrix();
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-2.5, 2.5, -2.5 * (GLfloat)h / (GLfloat)w, 2.5 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-2.5 * (GLfloat)w / (GLfloat)h, 2.5 * (GLfloat)w / (GLfloat)h, -2.5, 2.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 'a') bright_ambient = !bright_ambient;
    else if (key == 'f') flat = !flat;
    else return;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("scene");
    init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
