/* color_material: glColorMaterial(GL_FRONT, GL_DIFFUSE) lets glColor drive
   the diffuse reflectance of a lit sphere. The left, middle and right mouse
   buttons step the red, green and blue components. */
#include <GL/glut.h>

static GLfloat diffuse[4] = {0.5f, 0.5f, 0.5f, 1.0f};

static void init(void)
{
    GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat position[] = {1.0f, 1.0f, 1.0f, 0.0f};

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor4fv(diffuse);
    glutSolidSphere(1.0, 24, 18);
    /* a small torus whose colour follows the same material channel */
    glPushMatrix();
    glTranslatef(1.0f, -1.0f, 0.5f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(1.0f - diffuse[0], 1.0f - diffuse[1], 1.0f - diffuse[2]);
    glutSolidTorus(0.1, 0.3, 12, 24);
    glPopMatrix();
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-1.5, 1.5, -1.5 * (GLfloat)h / (GLfloat)w, 1.5 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-1.5 * (GLfloat)w / (GLfloat)h, 1.5 * (GLfloat)w / (GLfloat)h, -1.5, 1.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void step(int i)
{
    diffuse[i] += 0.1f;
    if (diffuse[i] > 1.0f) diffuse[i] = 0.0f;
}

static void mouse(int button, int state, int x, int y)
{
    (void)x;
    (void)y;
    if (state != GLUT_DOWN) return;
    switch (button) {
    case GLUT_LEFT_BUTTON: step(0); break;
    case GLUT_MIDDLE_BUTTON: step(1); break;
    case GLUT_RIGHT_BUTTON: step(2); break;
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("color_material");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
